// The MCAP writer's bytes, read back record by record as the spec lays them out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "duo/mission/mcap_writer.hpp"

namespace {

using duo::mission::McapWriter;
namespace fs = std::filesystem;

std::vector<std::uint8_t> read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

//! A cursor over the file's bytes, little-endian.
struct Reader {
  const std::vector<std::uint8_t>& b;
  std::size_t pos{0};
  std::uint64_t uint(int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t{b.at(pos + i)} << (8 * i);
    pos += n;
    return v;
  }
  std::string str() {
    const auto n = uint(4);
    std::string s(b.begin() + static_cast<long>(pos), b.begin() + static_cast<long>(pos + n));
    pos += n;
    return s;
  }
};

struct RecordView {
  std::uint8_t opcode;
  std::size_t start;  // of the record (its opcode)
  std::size_t content;
  std::uint64_t length;
};

//! Splits the bytes between the magics into records; fails the test when they do not tile.
std::vector<RecordView> records(const std::vector<std::uint8_t>& bytes) {
  std::vector<RecordView> out;
  std::size_t pos = 8;
  while (pos < bytes.size() - 8) {
    Reader r{bytes, pos + 1};
    RecordView v{bytes[pos], pos, pos + 9, r.uint(8)};
    out.push_back(v);
    pos = v.content + v.length;
  }
  EXPECT_EQ(pos, bytes.size() - 8) << "records do not end at the closing magic";
  return out;
}

class McapWriterTest : public ::testing::Test {
 protected:
  fs::path dir_ = fs::temp_directory_path() /
                  ("duo_mcap_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
};

TEST_F(McapWriterTest, WritesMagicHeaderRecordsSummaryAndFooter) {
  const fs::path file = dir_ / "a.mcap";
  McapWriter w;
  w.open(file);
  const auto schema =
      w.add_schema("std_msgs/msg/Header", "ros2msg", "builtin_interfaces/Time stamp\n");
  const auto ch = w.add_channel("/a", schema, "cdr", {{"offered_qos_profiles", "x"}});
  const std::vector<std::uint8_t> m1 = {0, 1, 0, 0, 7, 0, 0, 0};
  const std::vector<std::uint8_t> m2 = {0, 1, 0, 0, 9};
  w.write(ch, 2000, 1500, m1);
  w.write(ch, 1000, 900, m2);
  EXPECT_EQ(w.message_count(), 2U);
  w.close();
  w.close();  // idempotent

  const auto bytes = read_all(file);
  ASSERT_GE(bytes.size(), 16U);
  const std::vector<std::uint8_t> magic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 8), magic);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.end() - 8, bytes.end()), magic);

  const auto recs = records(bytes);
  std::vector<int> opcodes;
  for (const auto& r : recs) opcodes.push_back(r.opcode);
  // Header, Schema, Channel, 2 Messages, Data End | Schema, Channel, Statistics | 3 Summary
  // Offsets | Footer.
  EXPECT_EQ(opcodes, (std::vector<int>{0x01, 0x03, 0x04, 0x05, 0x05, 0x0F, 0x03, 0x04, 0x0B, 0x0E,
                                       0x0E, 0x0E, 0x02}));

  Reader h{bytes, recs[0].content};
  EXPECT_EQ(h.str(), "ros2");
  EXPECT_EQ(h.str(), "tetherduo");

  Reader s{bytes, recs[1].content};
  EXPECT_EQ(s.uint(2), 1U);
  EXPECT_EQ(s.str(), "std_msgs/msg/Header");
  EXPECT_EQ(s.str(), "ros2msg");
  EXPECT_EQ(s.str(), "builtin_interfaces/Time stamp\n");
  EXPECT_EQ(s.pos, recs[1].content + recs[1].length);

  Reader c{bytes, recs[2].content};
  EXPECT_EQ(c.uint(2), 1U);  // id
  EXPECT_EQ(c.uint(2), 1U);  // schema
  EXPECT_EQ(c.str(), "/a");
  EXPECT_EQ(c.str(), "cdr");
  EXPECT_EQ(c.uint(4), 4U + 20 + 4 + 1);  // the metadata map's byte length
  EXPECT_EQ(c.str(), "offered_qos_profiles");
  EXPECT_EQ(c.str(), "x");
  EXPECT_EQ(c.pos, recs[2].content + recs[2].length);

  Reader m{bytes, recs[3].content};
  EXPECT_EQ(m.uint(2), 1U);     // channel
  EXPECT_EQ(m.uint(4), 0U);     // sequence
  EXPECT_EQ(m.uint(8), 2000U);  // log time
  EXPECT_EQ(m.uint(8), 1500U);  // publish time
  EXPECT_EQ(recs[3].length, 2 + 4 + 8 + 8 + m1.size());
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + static_cast<long>(m.pos),
                                      bytes.begin() + static_cast<long>(m.pos + m1.size())),
            m1);
  Reader m_2{bytes, recs[4].content + 2};
  EXPECT_EQ(m_2.uint(4), 1U);  // the channel's next sequence number

  // Data End: the CRC of everything before it, from the opening magic on.
  ASSERT_EQ(recs[5].length, 4U);
  Reader data_end{bytes, recs[5].content};
  const std::span<const std::uint8_t> data_section(bytes.data(), recs[5].start);
  EXPECT_EQ(data_end.uint(4), duo::mission::crc32(data_section));

  Reader st{bytes, recs[8].content};
  EXPECT_EQ(st.uint(8), 2U);     // messages
  EXPECT_EQ(st.uint(2), 1U);     // schemas
  EXPECT_EQ(st.uint(4), 1U);     // channels
  EXPECT_EQ(st.uint(4), 0U);     // attachments
  EXPECT_EQ(st.uint(4), 0U);     // metadata
  EXPECT_EQ(st.uint(4), 0U);     // chunks
  EXPECT_EQ(st.uint(8), 1000U);  // first log time
  EXPECT_EQ(st.uint(8), 2000U);  // last log time
  EXPECT_EQ(st.uint(4), 10U);    // the counts map's byte length
  EXPECT_EQ(st.uint(2), 1U);
  EXPECT_EQ(st.uint(8), 2U);

  // Summary Offsets: each names its group's opcode, start and length.
  const std::map<int, std::size_t> first_of = {{0x03, 6}, {0x04, 7}, {0x0B, 8}};
  for (int i = 9; i < 12; ++i) {
    Reader o{bytes, recs[i].content};
    const auto group = static_cast<int>(o.uint(1));
    ASSERT_TRUE(first_of.count(group)) << group;
    const auto& target = recs[first_of.at(group)];
    EXPECT_EQ(o.uint(8), target.start);
    EXPECT_EQ(o.uint(8), 9 + target.length);
  }

  // Footer: summary start, summary offset start, CRC of the summary up to the CRC field.
  const auto& footer = recs[12];
  Reader f{bytes, footer.content};
  EXPECT_EQ(f.uint(8), recs[6].start);
  EXPECT_EQ(f.uint(8), recs[9].start);
  const std::span<const std::uint8_t> covered(bytes.data() + recs[6].start,
                                              footer.content + 16 - recs[6].start);
  EXPECT_EQ(f.uint(4), duo::mission::crc32(covered));
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  const std::span<const std::uint8_t> b(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  EXPECT_EQ(duo::mission::crc32(b), 0xCBF43926U);
  // Continued in two parts: the same.
  EXPECT_EQ(duo::mission::crc32(b.subspan(4), duo::mission::crc32(b.first(4))), 0xCBF43926U);
}

TEST_F(McapWriterTest, AnEmptyRecordingIsStillAWholeFile) {
  const fs::path file = dir_ / "empty.mcap";
  {
    McapWriter w;
    w.open(file);
  }  // the destructor closes it
  const auto recs = records(read_all(file));
  ASSERT_FALSE(recs.empty());
  EXPECT_EQ(recs.front().opcode, 0x01);
  EXPECT_EQ(recs.back().opcode, 0x02);
}

TEST_F(McapWriterTest, AFileThatCannotBeOpenedIsNamed) {
  McapWriter w;
  const fs::path file = dir_ / "no_such_dir" / "a.mcap";
  try {
    w.open(file);
    FAIL() << "opened " << file;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(w.is_open());
}

TEST_F(McapWriterTest, AFullDiskIsAnErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  McapWriter w;
  w.open("/dev/full");
  const auto ch = w.add_channel("/a", 0, "cdr");
  const std::vector<std::uint8_t> big(1 << 16, 0);
  try {
    for (int i = 0; i < 64; ++i) w.write(ch, 1, 1, big);
    w.close();
    FAIL() << "wrote 4 MiB to /dev/full";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(w.is_open());
}

TEST_F(McapWriterTest, UnknownIdsAreProgrammingErrors) {
  McapWriter w;
  w.open(dir_ / "ids.mcap");
  EXPECT_THROW(w.add_channel("/a", 3, "cdr"), std::logic_error);
  EXPECT_THROW(w.write(1, 0, 0, {}), std::logic_error);
}

}  // namespace
