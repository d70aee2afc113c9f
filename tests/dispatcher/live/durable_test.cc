// Durable live mode (docs/live.md, "Durable state"): the journal keeps every line and detects a
// torn or corrupt record; a session restarted on its journal is where it was; a repeated `seq`
// is acknowledged, not applied twice; and the crash test - the executable killed with SIGKILL
// at random points and restarted - answers exactly as the uninterrupted session.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/live/crash_harness.h"
#include "bench/live/live_session.h"
#include "dispatcher/live/durable_session.h"
#include "dispatcher/live/journal.h"
#include "planner/errors.h"

namespace fleetplan::dispatcher {
namespace {

using Json = nlohmann::json;

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "fleetplan-durable-test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::filesystem::remove(path);
  return path.string();
}

std::string read(const std::string& path) {
  return planner::read_text_file(path);
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

TEST(JournalTest, RecordsSurviveAReopen) {
  const std::string path = temp_path("records.journal");
  {
    Journal journal(path, 42);
    EXPECT_TRUE(journal.records().empty());
    journal.append(R"({"event":"tick","time":1})");
    journal.append("");  // a blank line is a record too
    journal.append("# a comment with a newline-free payload");
  }
  Journal again(path, 42);
  EXPECT_EQ(again.records(), (std::vector<std::string>{R"({"event":"tick","time":1})", "",
                                                       "# a comment with a newline-free payload"}));
  EXPECT_EQ(again.dropped_bytes(), 0u);
}

TEST(JournalTest, ATornOrCorruptRecordIsDroppedWithWhatFollows) {
  const std::string path = temp_path("torn.journal");
  {
    Journal journal(path, 7);
    for (int i = 0; i < 5; ++i) journal.append(R"({"event":"tick","time":)" + std::to_string(i) + "}");
  }
  const std::string whole = read(path);
  // Cut in the middle of the last record: it is dropped, the first four stay.
  write(path, whole.substr(0, whole.size() - 5));
  {
    Journal journal(path, 7);
    EXPECT_EQ(journal.records().size(), 4u);
    EXPECT_GT(journal.dropped_bytes(), 0u);
    journal.append(R"({"event":"tick","time":9})");  // appends after the good part
  }
  EXPECT_EQ(Journal(path, 7).records().back(), R"({"event":"tick","time":9})");
  // A flipped byte in the second record's payload: the checksum says so.
  std::string text = read(path);
  const std::size_t second = text.find("\"time\":1");
  text[second + 7] = '8';
  write(path, text);
  Journal damaged(path, 7);
  EXPECT_EQ(damaged.records().size(), 1u);
  EXPECT_GT(damaged.dropped_bytes(), 0u);
}

TEST(JournalTest, AnotherFleetsJournalOrAnotherFileIsRefused) {
  const std::string path = temp_path("fleet.journal");
  { Journal journal(path, 1); }
  EXPECT_THROW(Journal(path, 2), planner::InputError);
  const std::string other = temp_path("other.txt");
  write(other, "robots: []\n");
  EXPECT_THROW(Journal(other, 1), planner::InputError);
}

const char* kFleet = R"(
robots:
  - {name: tb1, capabilities: {move: 1}, position: [0, 0], speed: 1}
  - {name: tb2, capabilities: {move: 0.8}, position: [10, 0], speed: 1}
)";

std::vector<std::string> kLines = {
    R"({"seq":1,"event":"task","time":0,"task":{"id":"a","actions":[{"capability":"move","at":[3,4],"duration":1}]}})",
    R"({"seq":2,"event":"task","time":0.5,"task":{"id":"b","actions":[{"capability":"move","at":[9,1],"duration":2}]}})",
    R"({"seq":3,"event":"arrived","time":5,"robot":"tb1"})",
    R"({"seq":4,"event":"arrived","time":5.5,"robot":"tb2"})",
    R"({"seq":5,"event":"finished","time":6,"robot":"tb1"})",
    R"({"seq":6,"event":"finished","time":7.5,"robot":"tb2"})",
};

// Group commit: the lines of a batch are journaled with one sync before any of their replies is
// written, so a crash can take all of those replies with it - they all come again.
TEST(DurableSessionTest, ABatchIsJournaledTogetherAndAllItsRepliesComeAgainAfterARestart) {
  const std::string path = temp_path("batch.journal");
  std::vector<std::string> got;
  {
    DurableSession first(read_fleet(kFleet, "fleet.yaml"), {}, path, kFleet);
    got = first.handle_lines({kLines[0], kLines[1], kLines[2]});
  }
  ASSERT_GE(got.size(), 3u);
  {
    Journal journal(path, crc32(kFleet));
    EXPECT_EQ(journal.records(), (std::vector<std::string>{kLines[0], kLines[1], kLines[2]}));
  }
  DurableSession second(read_fleet(kFleet, "fleet.yaml"), {}, path, kFleet);
  const std::vector<std::string> again(second.resume_lines().begin() + 1,
                                       second.resume_lines().end());
  EXPECT_EQ(again, got);
  std::vector<std::string> too_many(DurableSession::kMaxBatch + 1, "");
  EXPECT_THROW(second.handle_lines(too_many), std::invalid_argument);
}

TEST(DurableSessionTest, ARestartedSessionIsWhereItWasAndSaysSo) {
  std::vector<std::string> uninterrupted;
  {
    LiveSession session(read_fleet(kFleet, "fleet.yaml"), {});
    for (const std::string& line : kLines) {
      for (std::string& r : session.handle_line(line)) uninterrupted.push_back(r);
    }
    uninterrupted.push_back(session.summary());
  }
  const std::string path = temp_path("session.journal");
  std::vector<std::string> got;
  {
    DurableSession first(read_fleet(kFleet, "fleet.yaml"), {}, path, kFleet);
    ASSERT_EQ(first.resume_lines().size(), 1u);
    EXPECT_EQ(Json::parse(first.resume_lines()[0])["lines"], 0);
    for (int i = 0; i < 3; ++i) {
      for (std::string& r : first.handle_line(kLines[i])) got.push_back(r);
    }
  }  // the process ends here, as if killed
  DurableSession second(read_fleet(kFleet, "fleet.yaml"), {}, path, kFleet);
  const auto& resume = second.resume_lines();
  ASSERT_FALSE(resume.empty());
  const Json resumed = Json::parse(resume[0]);
  EXPECT_EQ(resumed["command"], "resumed");
  EXPECT_EQ(resumed["lines"], 3);
  EXPECT_EQ(resumed["seq"], 3);
  EXPECT_EQ(resumed["next"], got.size() + 1);
  // The last line's replies come again, with their numbers.
  for (std::size_t k = 1; k < resume.size(); ++k) {
    EXPECT_NE(std::find(got.begin(), got.end(), resume[k]), got.end()) << resume[k];
  }
  // A resent line is acknowledged only; the rest goes on as if nothing had happened.
  const auto ack = second.handle_line(kLines[2]);
  ASSERT_EQ(ack.size(), 1u);
  EXPECT_EQ(Json::parse(ack[0])["command"], "ack");
  EXPECT_EQ(Json::parse(ack[0])["duplicate"], true);
  for (std::size_t i = 3; i < kLines.size(); ++i) {
    for (std::string& r : second.handle_line(kLines[i])) got.push_back(r);
  }
  got.push_back(second.summary());
  // The ack took a number: compare the replies without theirs ("n" comes first).
  const auto unnumbered = [](const std::string& r) { return r.substr(r.find(',') + 1); };
  std::vector<std::string> a, b;
  for (const auto& r : uninterrupted) a.push_back(unnumbered(r));
  for (const auto& r : got) {
    if (Json::parse(r)["command"] != "ack") b.push_back(unnumbered(r));
  }
  EXPECT_EQ(a, b);
}

TEST(DurableSessionTest, ASeqMustBeAPositiveInteger) {
  LiveSession session(read_fleet(kFleet, "fleet.yaml"), {});
  for (const char* line : {R"({"seq":0,"event":"tick","time":1})",
                           R"({"seq":-3,"event":"tick","time":1})",
                           R"({"seq":"7","event":"tick","time":1})",
                           R"({"seq":1.5,"event":"tick","time":1})"}) {
    const auto out = session.handle_line(line);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(Json::parse(out[0])["field"], "seq") << out[0];
  }
  EXPECT_DOUBLE_EQ(session.dispatcher().now(), 0);
}

// The crash test (bench_live runs it at benchmark size): 25 SIGKILLs over a session of 150
// tasks with robots leaving, rejoining and failing actions.
TEST(CrashTest, KilledAtRandomPointsTheServerAnswersAsTheUninterruptedOne) {
  bench::LiveSessionOptions options;
  options.tasks = 150;
  const bench::GeneratedSession session = bench::generate_live_session(3, options);
  EXPECT_EQ(session.tasks_done, options.tasks);
  bench::CrashOptions crash;
  crash.kills = 25;
  const auto dir = std::filesystem::temp_directory_path() / "fleetplan-crash-test";
  const bench::CrashOutcome outcome =
      bench::run_crash_test(FLEETPLAN_BINARY, session, dir.string(), crash);
  EXPECT_EQ(outcome.kills, 25);
  EXPECT_EQ(outcome.missing, 0);
  EXPECT_EQ(outcome.different, 0);
  EXPECT_EQ(outcome.extra, 0);
  EXPECT_TRUE(outcome.problems.empty()) << testing::PrintToString(outcome.problems);
  EXPECT_GT(outcome.replies, session.lines.size());
}

}  // namespace
}  // namespace fleetplan::dispatcher
