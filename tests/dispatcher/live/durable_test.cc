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

// Snapshots: every `snapshot_after` lines the state goes to the snapshot and the journal starts
// afresh; a session restarted from them is where it was, and goes on as the uninterrupted one.
struct Generated {
  bench::GeneratedSession session;
  Fleet fleet() const { return read_fleet(session.fleet, "generated-fleet.yaml"); }
  LiveOptions options() const {
    LiveOptions options;
    options.compact_after = 4;
    return options;
  }
};

Generated generated(std::uint64_t seed) {
  bench::LiveSessionOptions options;
  options.tasks = 120;
  options.leave_probability = 0.1;
  return {bench::generate_live_session(seed, options)};
}

// The replies from line `from` on, handled by `session`, then its summary.
template <class Session>
std::vector<std::string> rest_of(Session& session, const std::vector<std::string>& lines,
                                 std::size_t from) {
  std::vector<std::string> out;
  for (std::size_t k = from; k < lines.size(); ++k) {
    for (std::string& r : session.handle_line(lines[k])) out.push_back(std::move(r));
  }
  out.push_back(session.summary());
  return out;
}

TEST(SnapshotTest, ARestartFromTheSnapshotAndTheLinesAfterItGoesOnAsTheUninterruptedSession) {
  const Generated g = generated(5);
  const std::vector<std::string>& lines = g.session.lines;
  const std::string path = temp_path("snapshot.journal");
  std::filesystem::remove(snapshot_path(path));
  for (const std::size_t stop : {lines.size() / 3, 2 * lines.size() / 3}) {
    SCOPED_TRACE("stopped after line " + std::to_string(stop));
    std::filesystem::remove(path);
    std::filesystem::remove(snapshot_path(path));
    std::size_t snapshots = 0;
    {
      DurableSession first(g.fleet(), g.options(), path, g.session.fleet, /*snapshot_after=*/50);
      for (std::size_t k = 0; k < stop; ++k) first.handle_line(lines[k]);
      snapshots = first.snapshots();
    }  // the process ends here, as if killed
    EXPECT_GE(snapshots, stop / 50 - 1);
    {
      Journal journal(path, crc32(g.session.fleet));
      EXPECT_LT(journal.records().size(), 50u);  // the lines since the last snapshot only
      EXPECT_EQ(journal.base() + journal.records().size(), stop);
    }
    DurableSession second(g.fleet(), g.options(), path, g.session.fleet, 50);
    const Json resumed = Json::parse(second.resume_lines()[0]);
    EXPECT_EQ(resumed["lines"], stop);
    EXPECT_EQ(resumed["seq"], stop);  // the generator numbers its lines 1, 2, ...
    EXPECT_EQ(second.replayed(), stop);
    LiveSession uninterrupted(g.fleet(), g.options());
    for (std::size_t k = 0; k < stop; ++k) uninterrupted.handle_line(lines[k]);
    EXPECT_EQ(resumed["next"], uninterrupted.lines_written() + 1);
    EXPECT_EQ(rest_of(second, lines, stop), rest_of(uninterrupted, lines, stop));
  }
}

// A crash after the snapshot was written and before the journal started afresh: the journal
// still holds the lines the snapshot stands for, and they are not applied twice.
TEST(SnapshotTest, AJournalOlderThanItsSnapshotHasTheLinesTheSnapshotHoldsSkipped) {
  const Generated g = generated(6);
  const std::vector<std::string>& lines = g.session.lines;
  const std::string path = temp_path("older.journal");
  std::filesystem::remove(snapshot_path(path));
  const std::size_t stop = lines.size() / 2, snapshot_at = stop - 30;
  {
    DurableSession first(g.fleet(), g.options(), path, g.session.fleet, /*snapshot_after=*/0);
    for (std::size_t k = 0; k < stop; ++k) first.handle_line(lines[k]);
  }
  {
    LiveSession at(g.fleet(), g.options());
    for (std::size_t k = 0; k < snapshot_at; ++k) at.handle_line(lines[k]);
    write_snapshot(snapshot_path(path), crc32(g.session.fleet), snapshot_at,
                   [&](std::ostream& out) { at.save(out); });
  }
  DurableSession second(g.fleet(), g.options(), path, g.session.fleet, 0);
  EXPECT_EQ(Json::parse(second.resume_lines()[0])["lines"], stop);
  LiveSession uninterrupted(g.fleet(), g.options());
  for (std::size_t k = 0; k < stop; ++k) uninterrupted.handle_line(lines[k]);
  EXPECT_EQ(rest_of(second, lines, stop), rest_of(uninterrupted, lines, stop));
}

TEST(SnapshotTest, ADamagedOrMissingSnapshotIsAnErrorNotAFreshStart) {
  const Generated g = generated(7);
  const std::string path = temp_path("damaged.journal");
  std::filesystem::remove(snapshot_path(path));
  {
    DurableSession first(g.fleet(), g.options(), path, g.session.fleet, /*snapshot_after=*/20);
    for (std::size_t k = 0; k < 100; ++k) first.handle_line(g.session.lines[k]);
    ASSERT_GT(first.snapshots(), 0u);
  }
  std::string snapshot = read(snapshot_path(path));
  // A header without its line count is damaged: nothing after its newline is read as one.
  const std::size_t newline = snapshot.find('\n');
  const std::string header = snapshot.substr(0, newline);
  write(snapshot_path(path), header.substr(0, header.rfind(' ')) + snapshot.substr(newline));
  try {
    DurableSession again(g.fleet(), g.options(), path, g.session.fleet, 20);
    ADD_FAILURE() << "a snapshot without its line count was read";
  } catch (const planner::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged header"), std::string::npos) << e.what();
  }
  snapshot[snapshot.size() / 2] ^= 0x20;
  write(snapshot_path(path), snapshot);
  try {
    DurableSession again(g.fleet(), g.options(), path, g.session.fleet, 20);
    ADD_FAILURE() << "a damaged snapshot was read";
  } catch (const planner::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not check"), std::string::npos) << e.what();
  }
  std::filesystem::remove(snapshot_path(path));
  try {
    DurableSession again(g.fleet(), g.options(), path, g.session.fleet, 20);
    ADD_FAILURE() << "a journal went on without its snapshot";
  } catch (const planner::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is missing"), std::string::npos) << e.what();
  }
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
  // The server compacted and wrote snapshots (CrashOptions): kills came around them too.
  EXPECT_TRUE(std::filesystem::exists(dir / "state.journal.snapshot"));
}

}  // namespace
}  // namespace fleetplan::dispatcher
