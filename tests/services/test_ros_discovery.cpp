// ROS 2's discovery data without DDS (duo/services/ros_discovery.hpp): Humble's gids, the
// message our participants publish, and the graph of the nodes other participants announce.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "duo/services/ros_discovery.hpp"

namespace {

using namespace duo::services;
using namespace duo::services::ros_discovery;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

// A GUID of participant `p` (its 12-byte prefix all p) with entity id `e`.
Guid guid(std::uint8_t p, std::uint8_t e) {
  Guid g;
  g.bytes.fill(p);
  g.bytes[12] = 0;
  g.bytes[13] = 0;
  g.bytes[14] = e;
  g.bytes[15] = 0x03;
  return g;
}

Guid participant(std::uint8_t p) {
  Guid g = guid(p, 0x01);
  g.bytes[15] = 0xc1;  // ENTITYID_PARTICIPANT 0.0.1.c1
  return g;
}

TEST(RosDiscovery, AGidIsTheGuidThenEightZeros) {
  Guid g;
  for (std::size_t i = 0; i < g.bytes.size(); ++i) g.bytes[i] = static_cast<std::uint8_t>(i + 1);
  const Gid gid = gid_of(g);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(gid[i], i + 1) << i;
  for (std::size_t i = 16; i < 24; ++i) EXPECT_EQ(gid[i], 0) << i;
  EXPECT_EQ(guid_of(gid), g);
}

TEST(RosDiscovery, FullyQualifiedJoinsAsRosDoes) {
  EXPECT_EQ(fully_qualified("/duo/left", "bridge"), "/duo/left/bridge");
  EXPECT_EQ(fully_qualified("/", "talker"), "/talker");
  EXPECT_EQ(fully_qualified("", "talker"), "/talker");
}

TEST(RosDiscovery, OurParticipantAnnouncesItsOneNodeAndEveryEndpoint) {
  const auto info = participant_entities(participant(7), "/duo/left", "bridge",
                                         {guid(7, 1), guid(7, 2)}, {guid(7, 3)});
  EXPECT_EQ(info.gid, gid_of(participant(7)));
  ASSERT_EQ(info.nodes.size(), 1u);
  EXPECT_EQ(info.nodes[0].ns, "/duo/left");
  EXPECT_EQ(info.nodes[0].name, "bridge");
  EXPECT_THAT(info.nodes[0].readers, ElementsAre(gid_of(guid(7, 1)), gid_of(guid(7, 2))));
  EXPECT_THAT(info.nodes[0].writers, ElementsAre(gid_of(guid(7, 3))));
  // A node at the root has namespace "/", never empty (rcl refuses an empty one).
  EXPECT_EQ(participant_entities(participant(7), "", "n", {}, {}).nodes[0].ns, "/");
}

TEST(RosDiscovery, GraphNamesEachEndpointsNodeWithinItsOwnParticipant) {
  RosGraph graph;
  ParticipantEntities info;
  info.gid = gid_of(participant(9));
  info.nodes.push_back({"/ros_side", "talker", {}, {gid_of(guid(9, 1))}});
  info.nodes.push_back({"/", "listener", {gid_of(guid(9, 2))}, {}});
  graph.update(info);
  EXPECT_TRUE(graph.knows(participant(9)));
  EXPECT_THAT(graph.nodes_of(participant(9)), ElementsAre("/ros_side/talker", "/listener"));
  EXPECT_EQ(graph.node_of(guid(9, 1)), "/ros_side/talker");
  EXPECT_EQ(graph.node_of(guid(9, 2)), "/listener");
  EXPECT_EQ(graph.node_of(guid(9, 5)), "");  // its participant's, but no node announced it
  EXPECT_FALSE(graph.knows(participant(4)));
  EXPECT_THAT(graph.nodes_of(participant(4)), IsEmpty());

  // Another participant claiming participant 9's endpoint does not own it.
  ParticipantEntities liar;
  liar.gid = gid_of(participant(4));
  liar.nodes.push_back({"/", "liar", {}, {gid_of(guid(9, 1))}});
  graph.update(liar);
  EXPECT_EQ(graph.node_of(guid(9, 1)), "/ros_side/talker");
}

TEST(RosDiscovery, ALaterMessageReplacesTheParticipantsNodesAndRemoveForgetsThem) {
  RosGraph graph;
  ParticipantEntities info;
  info.gid = gid_of(participant(9));
  info.nodes.push_back({"/a", "one", {}, {gid_of(guid(9, 1))}});
  graph.update(info);
  info.nodes = {{"/a", "two", {}, {}}};
  graph.update(info);
  EXPECT_THAT(graph.nodes_of(participant(9)), ElementsAre("/a/two"));
  EXPECT_EQ(graph.node_of(guid(9, 1)), "");
  info.nodes.clear();  // a participant whose nodes are all gone is still known, with none
  graph.update(info);
  EXPECT_TRUE(graph.knows(participant(9)));
  EXPECT_THAT(graph.nodes_of(participant(9)), IsEmpty());
  graph.remove(guid(9, 3));  // any GUID of the participant: its prefix
  EXPECT_FALSE(graph.knows(participant(9)));
}

}  // namespace
