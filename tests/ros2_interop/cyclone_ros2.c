/* cyclone_ros2: a ROS 2 participant's side of ROS 2's discovery, on Cyclone DDS, for the
 * interoperability tests (test_ros2_interop.cpp). ROS 2 itself cannot be installed here, so this
 * plays it: the same topics, DDS type names and QoS as ROS 2 Humble's rmw (rmw_fastrtps'
 * init_rmw_context_impl.cpp; the types in ros2_types.idl).
 *
 *   cyclone_ros2 listen DOMAIN  prints every ros_discovery_info message it receives
 *   cyclone_ros2 talker DOMAIN  a ROS node /ros_side/talker: announces itself and its writer on
 *                               rt/chatter (std_msgs/msg/String), and publishes on it
 *   cyclone_ros2 pose DOMAIN    publishes a geometry_msgs/msg/PoseStamped on rt/cyclone/pose
 *
 * Each runs until SIGTERM or SIGINT, and prints to stdout, one flushed block per event (a test
 * program in C, outside our C++ code's spdlog rule). Gids print as ros2 prints them: 24 bytes
 * in hex, dot-separated. Cyclone's network setup comes from CYCLONEDDS_URI (the tests: loopback).
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "ros2_types.h"

typedef rmw_dds_common_msg_dds__ParticipantEntitiesInfo_ ParticipantInfo;
typedef rmw_dds_common_msg_dds__NodeEntitiesInfo_ NodeInfo;
typedef rmw_dds_common_msg_dds__Gid_ Gid;

static volatile sig_atomic_t stop = 0;

static void on_signal(int sig) {
  (void)sig;
  stop = 1;
}

static int fail(const char* what, dds_return_t rc) {
  fprintf(stderr, "cyclone_ros2: %s: %s\n", what, dds_strretcode(rc < 0 ? rc : -1));
  return 1;
}

static void print_gid(const char* label, const Gid* gid) {
  printf("%s ", label);
  for (int i = 0; i < 24; ++i) printf("%s%02x", i == 0 ? "" : ".", gid->data[i]);
  printf("\n");
}

/* rmw's gid of an entity: its GUID (16 bytes), the rest zero (rmw_fastrtps' create_rmw_gid;
 * rmw_cyclonedds does the same with dds_get_guid). */
static int gid_of(dds_entity_t entity, Gid* gid) {
  dds_guid_t guid;
  if (dds_get_guid(entity, &guid) != DDS_RETCODE_OK) return -1;
  memset(gid, 0, sizeof(*gid));
  memcpy(gid->data, guid.v, sizeof(guid.v));
  return 0;
}

/* A participant as ROS 2's: its user data carries the enclave, as rmw puts it there. */
static dds_entity_t ros_participant(dds_domainid_t domain) {
  static const char user_data[] = "enclave=/;";
  dds_qos_t* qos = dds_create_qos();
  dds_qset_userdata(qos, user_data, strlen(user_data));
  dds_entity_t participant = dds_create_participant(domain, qos, NULL);
  dds_delete_qos(qos);
  return participant;
}

/* ros_discovery_info's QoS: reliable, transient local, keep last 1 (writer) or keep all
 * (reader), as rmw_fastrtps Humble creates them. */
static dds_qos_t* discovery_qos(int writer) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  if (writer) {
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  } else {
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  }
  return qos;
}

static dds_entity_t discovery_topic(dds_entity_t participant) {
  return dds_create_topic(participant, &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
                          "ros_discovery_info", NULL, NULL);
}

static void print_info(const ParticipantInfo* info) {
  print_gid("participant", &info->gid);
  for (uint32_t n = 0; n < info->node_entities_info_seq._length; ++n) {
    const NodeInfo* node = &info->node_entities_info_seq._buffer[n];
    printf("  node namespace=%s name=%s\n", node->node_namespace, node->node_name);
    for (uint32_t i = 0; i < node->reader_gid_seq._length; ++i) {
      print_gid("    reader", &node->reader_gid_seq._buffer[i]);
    }
    for (uint32_t i = 0; i < node->writer_gid_seq._length; ++i) {
      print_gid("    writer", &node->writer_gid_seq._buffer[i]);
    }
  }
  printf("end\n");
  fflush(stdout);
}

static int run_listen(dds_entity_t participant) {
  dds_entity_t topic = discovery_topic(participant);
  if (topic < 0) return fail("ros_discovery_info topic", topic);
  dds_qos_t* qos = discovery_qos(0);
  dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) return fail("ros_discovery_info reader", reader);
  printf("listening\n");
  fflush(stdout);
  while (!stop) {
    void* samples[1] = {NULL};
    dds_sample_info_t infos[1];
    const dds_return_t n = dds_take(reader, samples, infos, 1, 1);
    if (n < 0) return fail("take", n);
    if (n == 0) {
      dds_sleepfor(DDS_MSECS(20));
      continue;
    }
    if (infos[0].valid_data) print_info((const ParticipantInfo*)samples[0]);
    dds_return_loan(reader, samples, n);
  }
  return 0;
}

static int run_talker(dds_entity_t participant) {
  dds_entity_t chatter =
      dds_create_topic(participant, &std_msgs_msg_dds__String__desc, "rt/chatter", NULL, NULL);
  if (chatter < 0) return fail("rt/chatter topic", chatter);
  /* rclcpp's default publisher QoS: reliable, volatile, keep last 10. */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  dds_entity_t writer = dds_create_writer(participant, chatter, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) return fail("rt/chatter writer", writer);

  dds_entity_t topic = discovery_topic(participant);
  if (topic < 0) return fail("ros_discovery_info topic", topic);
  qos = discovery_qos(1);
  dds_entity_t info_writer = dds_create_writer(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (info_writer < 0) return fail("ros_discovery_info writer", info_writer);

  Gid writer_gid;
  ParticipantInfo info;
  NodeInfo node;
  memset(&info, 0, sizeof(info));
  memset(&node, 0, sizeof(node));
  if (gid_of(participant, &info.gid) != 0 || gid_of(writer, &writer_gid) != 0) {
    return fail("dds_get_guid", -1);
  }
  strcpy(node.node_namespace, "/ros_side");
  strcpy(node.node_name, "talker");
  node.writer_gid_seq._length = node.writer_gid_seq._maximum = 1;
  node.writer_gid_seq._buffer = &writer_gid;
  info.node_entities_info_seq._length = info.node_entities_info_seq._maximum = 1;
  info.node_entities_info_seq._buffer = &node;
  const dds_return_t rc = dds_write(info_writer, &info);
  if (rc != DDS_RETCODE_OK) return fail("write ros_discovery_info", rc);
  print_info(&info);

  char text[64];
  std_msgs_msg_dds__String_ message = {text};
  for (unsigned count = 0; !stop; ++count) {
    snprintf(text, sizeof(text), "hello %u", count);
    dds_write(writer, &message);
    dds_sleepfor(DDS_MSECS(100));
  }
  return 0;
}

static int run_pose(dds_entity_t participant) {
  dds_entity_t topic = dds_create_topic(participant, &geometry_msgs_msg_dds__PoseStamped__desc,
                                        "rt/cyclone/pose", NULL, NULL);
  if (topic < 0) return fail("rt/cyclone/pose topic", topic);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  dds_entity_t writer = dds_create_writer(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) return fail("rt/cyclone/pose writer", writer);
  char frame[] = "cyclone";
  geometry_msgs_msg_dds__PoseStamped_ message;
  memset(&message, 0, sizeof(message));
  message.header.stamp.sec = 12;
  message.header.stamp.nanosec = 34;
  message.header.frame_id = frame;
  message.pose.position.x = 1.0;
  message.pose.position.y = 2.0;
  message.pose.position.z = 3.0;
  message.pose.orientation.w = 1.0;
  printf("publishing rt/cyclone/pose\n");
  fflush(stdout);
  while (!stop) {
    dds_write(writer, &message);
    dds_sleepfor(DDS_MSECS(100));
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: cyclone_ros2 listen|talker|pose DOMAIN\n");
    return 2;
  }
  char* end = NULL;
  const long domain = strtol(argv[2], &end, 10);
  if (*argv[2] == '\0' || *end != '\0' || domain < 0 || domain > 232) {
    fprintf(stderr, "cyclone_ros2: DOMAIN %s: not a domain id in [0, 232]\n", argv[2]);
    return 2;
  }
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  dds_entity_t participant = ros_participant((dds_domainid_t)domain);
  if (participant < 0) return fail("participant", participant);
  int rc = 2;
  if (strcmp(argv[1], "listen") == 0) {
    rc = run_listen(participant);
  } else if (strcmp(argv[1], "talker") == 0) {
    rc = run_talker(participant);
  } else if (strcmp(argv[1], "pose") == 0) {
    rc = run_pose(participant);
  } else {
    fprintf(stderr, "cyclone_ros2: %s: not a mode (listen, talker or pose)\n", argv[1]);
  }
  dds_delete(participant);
  return rc;
}
