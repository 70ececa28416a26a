// The visit order of the centerline's waypoints: an open travelling-salesman path with fixed
// ends. Exact by Held-Karp dynamic programming for few circles, 2-opt above.
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "duo/planner/centerline.hpp"

namespace duo::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<int> held_karp(const std::vector<std::vector<double>>& cost, int m) {
  const int goal = m + 1;
  const std::size_t states = std::size_t{1} << m;
  // dp[mask * m + j]: cheapest way from the start through the waypoints in `mask`, ending at
  // waypoint j+1 (which is in mask).
  std::vector<double> dp(states * m, kInf);
  std::vector<int> parent(states * m, -1);
  for (int j = 0; j < m; ++j) dp[(std::size_t{1} << j) * m + j] = cost[0][j + 1];
  for (std::size_t mask = 1; mask < states; ++mask) {
    for (int j = 0; j < m; ++j) {
      const double here = dp[mask * m + j];
      if (!(mask & (std::size_t{1} << j)) || here == kInf) continue;
      for (int k = 0; k < m; ++k) {
        if (mask & (std::size_t{1} << k)) continue;
        const std::size_t next = mask | (std::size_t{1} << k);
        const double c = here + cost[j + 1][k + 1];
        if (c < dp[next * m + k]) {
          dp[next * m + k] = c;
          parent[next * m + k] = j;
        }
      }
    }
  }
  const std::size_t full = states - 1;
  int last = -1;
  double best = kInf;
  for (int j = 0; j < m; ++j) {
    const double c = dp[full * m + j] + cost[j + 1][goal];
    if (c < best) {
      best = c;
      last = j;
    }
  }
  if (last < 0) throw NoPathError("centerline: no order of the circles connects start and goal");
  std::vector<int> order;
  std::size_t mask = full;
  for (int j = last; j >= 0;) {
    order.push_back(j + 1);
    const int p = parent[mask * m + j];
    mask &= ~(std::size_t{1} << j);
    j = p;
  }
  std::reverse(order.begin(), order.end());
  return order;
}

std::vector<int> two_opt(const std::vector<std::vector<double>>& cost, int m) {
  // Nearest neighbour from the start, then 2-opt moves until none improves.
  std::vector<int> order;
  std::vector<bool> used(m + 2, false);
  int at = 0;
  for (int step = 0; step < m; ++step) {
    int best = -1;
    for (int k = 1; k <= m; ++k) {
      if (!used[k] && (best < 0 || cost[at][k] < cost[at][best])) best = k;
    }
    used[best] = true;
    order.push_back(best);
    at = best;
  }
  std::vector<int> path = {0};
  path.insert(path.end(), order.begin(), order.end());
  path.push_back(m + 1);
  bool improved = true;
  while (improved) {
    improved = false;
    for (std::size_t a = 1; a + 1 < path.size(); ++a) {
      for (std::size_t b = a + 1; b + 1 < path.size(); ++b) {
        // Reverse path[a..b]: replaces edges (a-1, a) and (b, b+1) with (a-1, b) and (a, b+1).
        const double before = cost[path[a - 1]][path[a]] + cost[path[b]][path[b + 1]];
        const double after = cost[path[a - 1]][path[b]] + cost[path[a]][path[b + 1]];
        if (after < before - 1e-9) {
          std::reverse(path.begin() + static_cast<long>(a),
                       path.begin() + static_cast<long>(b) + 1);
          improved = true;
        }
      }
    }
  }
  return {path.begin() + 1, path.end() - 1};
}

}  // namespace

double tour_cost(const std::vector<std::vector<double>>& cost, const std::vector<int>& order) {
  int at = 0;
  double sum = 0.0;
  for (int k : order) {
    sum += cost[at][k];
    at = k;
  }
  return sum + cost[at][cost.size() - 1];
}

std::vector<int> order_visits(const std::vector<std::vector<double>>& cost, int exact_max) {
  if (cost.size() < 2) throw std::invalid_argument("order_visits: need at least start and goal");
  for (const auto& row : cost) {
    if (row.size() != cost.size()) throw std::invalid_argument("order_visits: cost must be square");
  }
  const int m = static_cast<int>(cost.size()) - 2;
  if (m == 0) return {};
  return m <= exact_max ? held_karp(cost, m) : two_opt(cost, m);
}

}  // namespace duo::planner
