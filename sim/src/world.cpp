#include "duo/sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duo/sim/map_rectangles.hpp"
#include "duo/sim/net_layout.hpp"
#include "duo/sim/polygon.hpp"

namespace duo::sim {
namespace {

// Box2D is tuned for bodies of 0.1-10 units and keeps a 5 mm skin (linear slop) around
// polygons. Our cubes are 5 cm and the net links 1 cm thick, so the world runs in decimetres:
// the skin becomes 0.5 mm. Every conversion goes through these helpers; mass and time keep
// their units, so forces scale by S, torques and inertias by S^2.
constexpr double S = 10.0;

b2Vec2 to_b2(const core::Vec2& p) { return b2Vec2(float(p.x() * S), float(p.y() * S)); }
core::Vec2 from_b2(const b2Vec2& p) { return core::Vec2(p.x / S, p.y / S); }

// Collision categories: the net slides past the robots (it hangs from their backs).
enum Category : uint16_t { kWall = 1, kRobot = 2, kObject = 4, kLink = 8 };

double cross(const core::Vec2& a, const core::Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

class ContactCounter : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    const uint16_t a = contact->GetFixtureA()->GetFilterData().categoryBits;
    const uint16_t b = contact->GetFixtureB()->GetFilterData().categoryBits;
    const auto pair = [&](uint16_t x, uint16_t y) {
      return (a == x && b == y) || (a == y && b == x);
    };
    if (pair(kRobot, kRobot)) ++counts.robot_robot;
    if (pair(kRobot, kWall)) ++counts.robot_obstacle;
    if (pair(kRobot, kObject)) ++counts.robot_object;
  }
  ContactCounts counts;
};

// A rigid body's velocity state in SI units, for the wheel-floor impulses.
struct PlanarVelocity {
  core::Vec2 v;  // of the centre of mass
  double w{0.0};
  double inv_mass{0.0}, inv_inertia{0.0};  // centroidal
  double along(const core::Vec2& r, const core::Vec2& u) const {
    return (v + w * core::Vec2(-r.y(), r.x())).dot(u);
  }
  double inv_effective_mass(const core::Vec2& r, const core::Vec2& u) const {
    const double rxu = cross(r, u);
    return inv_mass + rxu * rxu * inv_inertia;
  }
  void apply(const core::Vec2& r, const core::Vec2& u, double impulse) {
    v += inv_mass * impulse * u;
    w += inv_inertia * cross(r, u) * impulse;
  }
};

// One velocity constraint "the speed of point r along u is zero", with the accumulated
// impulse clamped to +-limit (Coulomb friction solved the Box2D way).
struct FrictionRow {
  core::Vec2 r, u;
  double limit{0.0};
  double accumulated{0.0};
  void solve(PlanarVelocity& s) {
    const double k = s.inv_effective_mass(r, u);
    if (k <= 0.0) return;
    const double wanted = -s.along(r, u) / k;
    const double next = std::clamp(accumulated + wanted, -limit, limit);
    s.apply(r, u, next - accumulated);
    accumulated = next;
  }
};

}  // namespace

const char* to_string(Side side) { return side == Side::kLeft ? "left" : "right"; }

class World::Impl {
 public:
  Impl(const WorldSetup& setup, const SimParams& params, const RobotDescription& robot);

  void step();
  RobotState robot_state(Side side) const;
  std::vector<core::Vec2> net_points() const;
  core::Vec2 anchor(Side side) const {
    return from_b2(
        robots_[index(side)].body->GetWorldPoint(b2Vec2(float(robot_.footprint_back * S), 0.0f)));
  }

  struct Robot {
    b2Body* body{nullptr};
    std::array<double, 2> torque{0.0, 0.0};  // shaft torque, left and right wheel
    std::array<double, 2> wheel_angle{0.0, 0.0};
    std::array<double, 2> wheel_velocity{0.0, 0.0};
  };
  struct Link {
    b2Body* a;
    b2Body* b;
  };

  SimParams params_;
  SimRobot robot_;                     // body and wheels of the description, tyres of params_
  b2World world_{b2Vec2(0.0f, 0.0f)};  // top-down: no gravity in the plane
  ContactCounter counter_;
  b2Body* ground_{nullptr};
  std::array<Robot, 2> robots_;
  std::vector<b2Body*> objects_;
  std::vector<b2Body*> links_;
  std::vector<Link> damped_joints_;
  std::vector<StaticBox> boxes_;
  double net_length_{0.0};
  double link_length_{0.0};
  std::uint64_t steps_{0};

 private:
  void build_map(const core::OccupancyGrid& grid);
  void add_static_box(b2Body* body, const core::Vec2& center, const core::Vec2& size);
  b2Body* make_robot(const core::Pose2& pose);
  void make_object(const ObjectSetup& object);
  void make_net(double length);
  void add_floor_friction(b2Body* body, double max_force, double max_torque);
  void drive(Robot& robot);
  void damp_joints();
  void integrate_wheels(Robot& robot);
};

World::Impl::Impl(const WorldSetup& setup, const SimParams& params, const RobotDescription& robot)
    : params_(params), robot_(make_sim_robot(robot, params.robot)) {
  config::validate(params_, "sim config", "physics");
  world_.SetContactListener(&counter_);
  b2BodyDef ground_def;
  ground_ = world_.CreateBody(&ground_def);
  build_map(setup.grid);
  for (Side side : kSides) robots_[index(side)].body = make_robot(setup.start[index(side)]);
  for (const auto& object : setup.objects) make_object(object);
  if (setup.net_length > 0.0) make_net(setup.net_length);
}

void World::Impl::add_static_box(b2Body* body, const core::Vec2& center, const core::Vec2& size) {
  b2PolygonShape shape;
  shape.SetAsBox(float(size.x() / 2 * S), float(size.y() / 2 * S), to_b2(center), 0.0f);
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.friction = float(robot_.body_friction);
  fixture.filter.categoryBits = kWall;
  body->CreateFixture(&fixture);
  boxes_.push_back({center, size});
}

void World::Impl::build_map(const core::OccupancyGrid& grid) {
  if (grid.width() <= 0 || grid.height() <= 0) throw std::invalid_argument("the map is empty");
  b2BodyDef def;  // static
  b2Body* walls = world_.CreateBody(&def);
  const double res = grid.resolution();
  for (const CellRect& r : merge_occupied_cells(grid)) {
    const core::Vec2 center =
        grid.origin() + res * core::Vec2(r.x0 + r.width / 2.0, r.y0 + r.height / 2.0);
    add_static_box(walls, center, res * core::Vec2(r.width, r.height));
  }
  // The border: everything outside the map is an obstacle.
  const core::Vec2 lo = grid.origin();
  const core::Vec2 hi = lo + grid.size_m();
  const double t = params_.wall_thickness;
  const double w = hi.x() - lo.x() + 2 * t;
  const double h = hi.y() - lo.y();
  add_static_box(walls, {(lo.x() + hi.x()) / 2, lo.y() - t / 2}, {w, t});
  add_static_box(walls, {(lo.x() + hi.x()) / 2, hi.y() + t / 2}, {w, t});
  add_static_box(walls, {lo.x() - t / 2, (lo.y() + hi.y()) / 2}, {t, h});
  add_static_box(walls, {hi.x() + t / 2, (lo.y() + hi.y()) / 2}, {t, h});
}

b2Body* World::Impl::make_robot(const core::Pose2& pose) {
  const SimRobot& rp = robot_;
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(pose.position());
  def.angle = float(pose.phi);
  def.allowSleep = false;
  def.bullet = true;  // robot against robot: no tunnelling at any speed
  b2Body* body = world_.CreateBody(&def);
  b2PolygonShape shape;
  const double hx = (rp.footprint_front - rp.footprint_back) / 2;
  const core::Vec2 c((rp.footprint_front + rp.footprint_back) / 2, 0.0);
  shape.SetAsBox(float(hx * S), float(rp.footprint_half_width * S), to_b2(c), 0.0f);
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.friction = float(rp.body_friction);
  fixture.filter.categoryBits = kRobot;
  fixture.filter.maskBits = kWall | kRobot | kObject;
  body->CreateFixture(&fixture);
  // Mass and inertia of Table I, the CoM d ahead of the axle. J is M33 of Eq. 13, the inertia
  // about the pose point (the axle midpoint), which is what Box2D wants: I about the origin.
  b2MassData mass;
  mass.mass = float(rp.mass);
  mass.center = b2Vec2(float(rp.com_offset * S), 0.0f);
  mass.I = float(rp.inertia * S * S);
  body->SetMassData(&mass);
  return body;
}

void World::Impl::add_floor_friction(b2Body* body, double max_force, double max_torque) {
  b2FrictionJointDef def;
  def.Initialize(ground_, body, body->GetWorldCenter());
  def.maxForce = float(max_force * S);
  def.maxTorque = float(max_torque * S * S);
  world_.CreateJoint(&def);
}

void World::Impl::make_object(const ObjectSetup& object) {
  if (!(object.size > 0.0) || !(object.mass > 0.0)) {
    throw std::invalid_argument("an object needs a positive size and mass");
  }
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(object.position);
  b2Body* body = world_.CreateBody(&def);
  b2PolygonShape shape;
  shape.SetAsBox(float(object.size / 2 * S), float(object.size / 2 * S));
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.friction = float(params_.objects.contact_friction);
  fixture.filter.categoryBits = kObject;
  body->CreateFixture(&fixture);
  b2MassData mass;
  mass.mass = float(object.mass);
  mass.center = b2Vec2(0.0f, 0.0f);
  mass.I = float(object.mass * object.size * object.size / 6.0 * S * S);  // cube about z
  body->SetMassData(&mass);
  // Coulomb friction with the floor; the torque is mu*N times the mean distance of a square's
  // area from its centre (0.3826 * side).
  const double normal = object.mass * params_.gravity;
  add_floor_friction(body, params_.objects.floor_friction * normal,
                     params_.objects.floor_friction * normal * 0.3826 * object.size);
  objects_.push_back(body);
}

void World::Impl::make_net(double length) {
  const NetParams& np = params_.net;
  const int count = net_link_count(length, np.link_length);
  net_length_ = length;
  link_length_ = length / count;
  b2Body* left = robots_[0].body;
  b2Body* right = robots_[1].body;
  // The fold lies behind the robots: opposite to their mean heading.
  const core::Vec2 back =
      -from_b2(left->GetWorldVector(b2Vec2(1, 0))) - from_b2(right->GetWorldVector(b2Vec2(1, 0)));
  const std::vector<core::Vec2> points =
      lay_out_net(anchor(Side::kLeft), anchor(Side::kRight), back, count, link_length_);

  const double normal = np.link_mass * params_.gravity;
  b2Body* previous = left;
  for (int k = 0; k < count; ++k) {
    const core::Vec2 a = points[k];
    const core::Vec2 b = points[k + 1];
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_b2((a + b) / 2);
    def.angle = float(std::atan2(b.y() - a.y(), b.x() - a.x()));
    b2Body* link = world_.CreateBody(&def);
    b2PolygonShape shape;
    shape.SetAsBox(float(link_length_ / 2 * S), float(np.link_width / 2 * S));
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.friction = float(np.floor_friction);
    fixture.filter.categoryBits = kLink;
    fixture.filter.maskBits = kWall | kObject;
    link->CreateFixture(&fixture);
    b2MassData mass;
    mass.mass = float(np.link_mass);
    mass.center = b2Vec2(0.0f, 0.0f);
    mass.I = float(np.link_mass * (link_length_ * link_length_ + np.link_width * np.link_width) /
                   12.0 * S * S);
    link->SetMassData(&mass);
    add_floor_friction(link, np.floor_friction * normal,
                       np.floor_friction * normal * link_length_ / 4);  // rod: mean |x| = l/4

    b2RevoluteJointDef joint;
    joint.Initialize(previous, link, to_b2(a));
    world_.CreateJoint(&joint);
    damped_joints_.push_back({previous, link});
    links_.push_back(link);
    previous = link;
  }
  b2RevoluteJointDef last;
  last.Initialize(previous, right, to_b2(points.back()));
  world_.CreateJoint(&last);
  damped_joints_.push_back({previous, right});

  // The net is inextensible: a rope between the two anchors stops the chain's joints from
  // stretching under the robots' pull (a 2 g chain between 1.43 kg bodies is a stiff
  // mass-ratio problem for any iterative solver).
  b2DistanceJointDef rope;
  rope.Initialize(left, right, to_b2(points.front()), to_b2(points.back()));
  rope.minLength = 0.0f;
  rope.maxLength = float(length * S);
  rope.length = float(length * S);
  rope.stiffness = 0.0f;
  rope.damping = 0.0f;
  rope.collideConnected = true;
  world_.CreateJoint(&rope);
}

namespace {
double centroidal_inverse_inertia(const b2Body* body) {
  const double mass = body->GetMass();
  const b2Vec2 c = body->GetLocalCenter();
  const double inertia = body->GetInertia() - mass * (c.x * c.x + c.y * c.y);
  return inertia > 0.0 ? 1.0 / inertia : 0.0;
}
}  // namespace

void World::Impl::drive(Robot& robot) {
  const SimRobot& rp = robot_;
  const double dt = params_.step;
  b2Body* body = robot.body;
  const double weight = rp.mass * params_.gravity;
  const double wheel_load = weight / 2;

  PlanarVelocity state;
  state.v = from_b2(body->GetLinearVelocity());
  state.w = body->GetAngularVelocity();
  state.inv_mass = 1.0 / rp.mass;
  // Centroidal inertia: J is about the axle, the CoM is d ahead of it.
  state.inv_inertia = 1.0 / (rp.inertia - rp.mass * rp.com_offset * rp.com_offset);

  const core::Vec2 forward = from_b2(body->GetWorldVector(b2Vec2(float(S), 0)));
  const core::Vec2 leftward(-forward.y(), forward.x());
  const core::Vec2 com = from_b2(body->GetWorldCenter());
  const core::Vec2 axle = from_b2(body->GetPosition());
  const double R = rp.wheel_separation / 2;
  const std::array<core::Vec2, 2> wheel_r{axle + R * leftward - com, axle - R * leftward - com};

  // Traction: the shaft torque pushes the floor through the tyre, up to mu * load.
  const double grip = rp.traction_friction * wheel_load;
  for (int i = 0; i < 2; ++i) {
    const double force = std::clamp(robot.torque[i] / rp.wheel_radius, -grip, grip);
    state.apply(wheel_r[i], forward, force * dt);
  }
  // The floor's answer, solved as friction rows: no side slip of the axle (the
  // non-holonomic constraint, as strong as the tyres' lateral grip) and rolling resistance.
  std::array<FrictionRow, 3> rows{
      FrictionRow{axle - com, leftward, rp.lateral_friction * weight * dt},
      FrictionRow{wheel_r[0], forward, rp.rolling_resistance * wheel_load * dt},
      FrictionRow{wheel_r[1], forward, rp.rolling_resistance * wheel_load * dt}};
  for (int iteration = 0; iteration < 4; ++iteration) {
    for (auto& row : rows) row.solve(state);
  }
  body->SetLinearVelocity(to_b2(state.v));
  body->SetAngularVelocity(float(state.w));
}

void World::Impl::damp_joints() {
  // Viscous joint damping c * (w_b - w_a), solved implicitly so it is stable for the light
  // links at any step.
  const double c = params_.net.joint_damping;
  if (c <= 0.0) return;
  const double dt = params_.step;
  for (const Link& j : damped_joints_) {
    const double ia = centroidal_inverse_inertia(j.a);
    const double ib = centroidal_inverse_inertia(j.b);
    const double rel = j.b->GetAngularVelocity() - j.a->GetAngularVelocity();
    // Box2D inertias are in kg unit^2: back to 1/(kg m^2).
    const double ia_si = ia * S * S;
    const double ib_si = ib * S * S;
    const double p = c * rel * dt / (1.0 + c * dt * (ia_si + ib_si));  // [N m s]
    j.a->SetAngularVelocity(float(j.a->GetAngularVelocity() + p * ia_si));
    j.b->SetAngularVelocity(float(j.b->GetAngularVelocity() - p * ib_si));
  }
}

void World::Impl::integrate_wheels(Robot& robot) {
  const SimRobot& rp = robot_;
  const b2Body* body = robot.body;
  const double v = from_b2(body->GetLinearVelocityFromLocalPoint(b2Vec2(0, 0)))
                       .dot(from_b2(body->GetWorldVector(b2Vec2(float(S), 0))));
  const double w = body->GetAngularVelocity();
  const double R = rp.wheel_separation / 2;
  robot.wheel_velocity = {(v - w * R) / rp.wheel_radius, (v + w * R) / rp.wheel_radius};
  for (int i = 0; i < 2; ++i) robot.wheel_angle[i] += robot.wheel_velocity[i] * params_.step;
}

void World::Impl::step() {
  for (auto& robot : robots_) drive(robot);
  damp_joints();
  world_.Step(float(params_.step), params_.velocity_iterations, params_.position_iterations);
  for (auto& robot : robots_) integrate_wheels(robot);
  ++steps_;
}

RobotState World::Impl::robot_state(Side side) const {
  const Robot& robot = robots_[index(side)];
  const b2Body* body = robot.body;
  RobotState s;
  const core::Vec2 p = from_b2(body->GetPosition());
  s.pose = core::Pose2{p.x(), p.y(), core::wrap_angle(body->GetAngle())};
  const core::Vec2 velocity = from_b2(body->GetLinearVelocityFromLocalPoint(b2Vec2(0, 0)));
  const core::Vec2 forward = from_b2(body->GetWorldVector(b2Vec2(float(S), 0)));
  s.v = velocity.dot(forward);
  s.lateral_v = velocity.dot(core::Vec2(-forward.y(), forward.x()));
  s.omega = body->GetAngularVelocity();
  for (int i = 0; i < 2; ++i) {
    s.wheels[i] = WheelState{robot.wheel_angle[i], robot.wheel_velocity[i], robot.torque[i]};
  }
  return s;
}

std::vector<core::Vec2> World::Impl::net_points() const {
  std::vector<core::Vec2> points;
  if (links_.empty()) return points;
  points.reserve(links_.size() + 1);
  points.push_back(anchor(Side::kLeft));
  const b2Vec2 back_end(float(-link_length_ / 2 * S), 0.0f);
  for (std::size_t k = 1; k < links_.size(); ++k) {
    points.push_back(from_b2(links_[k]->GetWorldPoint(back_end)));
  }
  points.push_back(anchor(Side::kRight));
  return points;
}

// --- World ----------------------------------------------------------------------------------

World::World(const WorldSetup& setup, const SimParams& params, const RobotDescription& robot)
    : impl_(std::make_unique<Impl>(setup, params, robot)) {}
World::~World() = default;

void World::set_wheel_torques(Side side, double left, double right) {
  if (!std::isfinite(left) || !std::isfinite(right)) {
    throw std::invalid_argument(std::string("wheel torque of the ") + to_string(side) +
                                " robot is not finite");
  }
  impl_->robots_[index(side)].torque = {left, right};
}
void World::step() { impl_->step(); }

void World::restart_as(World& fresh) {
  std::swap(impl_, fresh.impl_);
  // What goes on across the reset: the clock and the encoders.
  impl_->steps_ = fresh.impl_->steps_;
  for (Side side : kSides) {
    impl_->robots_[index(side)].wheel_angle = fresh.impl_->robots_[index(side)].wheel_angle;
  }
}
double World::time() const { return double(impl_->steps_) * impl_->params_.step; }
std::uint64_t World::steps() const { return impl_->steps_; }
double World::step_size() const { return impl_->params_.step; }
const SimRobot& World::sim_robot() const { return impl_->robot_; }
RobotState World::robot(Side side) const { return impl_->robot_state(side); }

std::vector<ObjectState> World::objects() const {
  const std::vector<core::Vec2> ring = impl_->net_points();
  std::vector<ObjectState> out;
  out.reserve(impl_->objects_.size());
  for (const b2Body* body : impl_->objects_) {
    ObjectState s;
    s.position = from_b2(body->GetPosition());
    s.yaw = core::wrap_angle(body->GetAngle());
    s.in_net = point_in_polygon(ring, s.position);
    out.push_back(s);
  }
  return out;
}

std::vector<core::Vec2> World::net_points() const { return impl_->net_points(); }
core::Vec2 World::anchor(Side side) const { return impl_->anchor(side); }
int World::net_links() const { return static_cast<int>(impl_->links_.size()); }
double World::net_link_length() const { return impl_->link_length_; }
double World::net_length() const { return impl_->net_length_; }
ContactCounts World::contacts() const { return impl_->counter_.counts; }
const std::vector<World::StaticBox>& World::static_boxes() const { return impl_->boxes_; }

}  // namespace duo::sim
