// BenchmarkDatabase shared by several connections: the schema read inside the write transaction,
// one run per trial, claims and their staleness, the migration of version-0 databases. Real
// SQLite files; a dead owner is a real process that has exited.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/report_writer.h"
#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

using testing::count;
using testing::TempDir;

ExperimentRecord record() {
  ExperimentRecord r;
  r.name = "x/potential-2d";
  r.configHash = "h";
  r.runCount = 3;
  return r;
}

TrialResult result(int trial, RunStatus status, CounterList counters = {}) {
  TrialResult r;
  r.trial = trial;
  r.seed = 10 + static_cast<std::uint64_t>(trial);
  r.status = status;
  r.stats.bestCost = 2.0 + trial;
  r.counters = std::move(counters);
  r.progress = {{0.05, 3.0, 10, 0, 5, 4, 7, 3}};
  if (status == RunStatus::kCrash) r.error = "crashed " + std::to_string(trial);
  return r;
}

/// The pid of a process that has exited (and been reaped).
std::int64_t deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

// Two connections opened before either wrote: the second used to add the first one's counter
// columns again from its stale cached column list ("duplicate column name: rr_samples").
TEST(BenchmarkDatabaseSharing, CounterColumnsAreReadInsideTheWriteTransaction) {
  TempDir dir("columns");
  const std::string path = (dir / "b.db").string();
  BenchmarkDatabase a(path, true);
  BenchmarkDatabase b(path, true);
  const std::int64_t e = a.findOrCreateExperiment(record());
  const std::int64_t p = a.findOrCreatePlanner("p", "");
  EXPECT_EQ(b.findOrCreateExperiment(record()), e);
  EXPECT_EQ(b.findOrCreatePlanner("p", ""), p);
  const CounterList counters{{"rr_samples", 4}, {"rr_rejections", 2}};
  EXPECT_TRUE(a.insertRun(e, p, result(0, RunStatus::kExactSolution, counters)));
  EXPECT_TRUE(b.insertRun(e, p, result(1, RunStatus::kExactSolution, counters)));
  EXPECT_TRUE(b.insertRun(e, p, result(2, RunStatus::kTimeout, {{"les_restarts", 5}})));
  EXPECT_TRUE(a.insertRun(e, p, result(3, RunStatus::kExactSolution, {{"les_restarts", 6}})));
  EXPECT_EQ(count(a.connection(), "SELECT SUM(rr_samples) + SUM(les_restarts) FROM runs"), 19);
}

// `runs` holds one run per (experiment, planner, trial): a second result of a stored trial is
// not written (another process stored it first), a Crash run is replaced and counted as a retry.
TEST(BenchmarkDatabaseSharing, OneRunPerTrialAndCrashesAreReplaced) {
  TempDir dir("unique");
  BenchmarkDatabase db((dir / "b.db").string(), true);
  const std::int64_t e = db.findOrCreateExperiment(record());
  const std::int64_t p = db.findOrCreatePlanner("p", "");
  EXPECT_TRUE(db.insertRun(e, p, result(0, RunStatus::kExactSolution), 1.5));
  TrialResult again = result(0, RunStatus::kTimeout);
  again.stats.bestCost = 99.0;
  EXPECT_FALSE(db.insertRun(e, p, again, 1.5));
  SqliteConnection& c = db.connection();
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 1);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs WHERE best_cost = 2 AND status = 6"), 1);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM progress"), 1);
  EXPECT_DOUBLE_EQ(db.experiments()[0].totalTime, 1.5);  // only what was stored
  // The raw constraint: another row of the trial is refused by SQLite itself.
  EXPECT_THROW(c.exec("INSERT INTO runs (experimentid, plannerid, trial) VALUES (" +
                      std::to_string(e) + ", " + std::to_string(p) + ", 0)"),
               Error);

  EXPECT_TRUE(db.insertRun(e, p, result(1, RunStatus::kCrash)));
  EXPECT_TRUE(db.insertRun(e, p, result(1, RunStatus::kCrash)));
  EXPECT_TRUE(db.insertRun(e, p, result(1, RunStatus::kExactSolution)));
  const std::vector<StoredTrial> stored = db.storedTrials(e, p);
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[1].trial, 1);
  EXPECT_EQ(stored[1].status, RunStatus::kExactSolution);
  EXPECT_EQ(stored[1].retries, 2);
  EXPECT_EQ(stored[0].retries, 0);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM progress WHERE runid NOT IN (SELECT id FROM runs)"), 0);
}

TEST(BenchmarkDatabaseSharing, ClaimsSplitTrialsAndStaleOnesAreTakenOver) {
  TempDir dir("claims");
  const std::string path = (dir / "b.db").string();
  BenchmarkDatabase db(path, true);
  BenchmarkDatabase other(path, true);
  const TrialKey k0{db.findOrCreateExperiment(record()), db.findOrCreatePlanner("p", ""), 0};
  const TrialKey k1{k0.experimentId, k0.plannerId, 1};
  const ClaimOwner me = ClaimOwner::thisProcess();
  const ClaimOwner remote{"another-host", 4242, 77, "another-host:4242:1"};
  const ClaimPolicy policy;  // stale after 120 s, one retry
  const double now = 1.0e9;

  EXPECT_EQ(db.claimTrial(k0, me, policy, now), ClaimOutcome::kClaimed);
  EXPECT_EQ(db.claimTrial(k0, me, policy, now + 1), ClaimOutcome::kClaimed);  // renewed
  EXPECT_EQ(other.claimTrial(k0, remote, policy, now + 2), ClaimOutcome::kTaken);
  EXPECT_EQ(other.claimTrial(k1, remote, policy, now + 2), ClaimOutcome::kClaimed);
  // The remote owner's heartbeat keeps its claim; without one it goes stale after 120 s.
  other.heartbeat(remote, now + 100);
  EXPECT_EQ(db.claimTrial(k1, me, policy, now + 200), ClaimOutcome::kTaken);
  EXPECT_EQ(db.claimTrial(k1, me, policy, now + 221), ClaimOutcome::kClaimed);
  EXPECT_EQ(
      count(db.connection(), "SELECT COUNT(*) FROM trialClaims WHERE owner = '" + me.token + "'"),
      2);
  // Storing a trial removes its claims, in the same transaction.
  EXPECT_TRUE(db.insertRun(k0.experimentId, k0.plannerId, result(0, RunStatus::kExactSolution)));
  EXPECT_EQ(count(db.connection(), "SELECT COUNT(*) FROM trialClaims WHERE trial = 0"), 0);
  EXPECT_EQ(other.claimTrial(k0, remote, policy, now + 300), ClaimOutcome::kStored);
  db.releaseClaims(me);
  EXPECT_EQ(count(db.connection(), "SELECT COUNT(*) FROM trialClaims"), 0);

  // On this host, a claim of a process that is gone is free at once, a live one's holds, and
  // one whose pid now belongs to a process started at another time is free.
  const TrialKey k2{k0.experimentId, k0.plannerId, 2};
  const ClaimOwner dead{me.host, deadPid(), 0, me.host + ":dead"};
  EXPECT_EQ(other.claimTrial(k2, dead, policy, now), ClaimOutcome::kClaimed);
  EXPECT_EQ(db.claimTrial(k2, me, policy, now + 1), ClaimOutcome::kClaimed);
  ASSERT_GT(me.started, 0);
  const TrialKey k3{k0.experimentId, k0.plannerId, 3};
  const ClaimOwner live{me.host, me.pid, me.started, me.host + ":live"};
  EXPECT_EQ(other.claimTrial(k3, live, policy, now), ClaimOutcome::kClaimed);
  EXPECT_EQ(db.claimTrial(k3, me, policy, now + 1), ClaimOutcome::kTaken);
  const TrialKey k4{k0.experimentId, k0.plannerId, 4};
  const ClaimOwner reused{me.host, me.pid, me.started + 1, me.host + ":reused"};
  EXPECT_EQ(other.claimTrial(k4, reused, policy, now), ClaimOutcome::kClaimed);
  EXPECT_EQ(db.claimTrial(k4, me, policy, now + 1), ClaimOutcome::kClaimed);
}

TEST(BenchmarkDatabaseSharing, CrashedTrialsAreClaimedAgainUpToTheRetryCount) {
  TempDir dir("retry");
  BenchmarkDatabase db((dir / "b.db").string(), true);
  const TrialKey k{db.findOrCreateExperiment(record()), db.findOrCreatePlanner("p", ""), 0};
  const ClaimOwner me = ClaimOwner::thisProcess();
  ClaimPolicy noRetry;
  noRetry.maxRetries = 0;
  const ClaimPolicy once;
  EXPECT_TRUE(db.insertRun(k.experimentId, k.plannerId, result(0, RunStatus::kCrash)));
  EXPECT_EQ(db.claimTrial(k, me, noRetry, 1.0), ClaimOutcome::kStored);
  EXPECT_EQ(db.claimTrial(k, me, once, 1.0), ClaimOutcome::kClaimed);
  EXPECT_TRUE(db.insertRun(k.experimentId, k.plannerId, result(0, RunStatus::kCrash)));
  EXPECT_EQ(db.storedTrials(k.experimentId, k.plannerId).at(0).retries, 1);
  EXPECT_EQ(db.claimTrial(k, me, once, 2.0), ClaimOutcome::kStored);  // retried once already
  EXPECT_EQ(db.storedTrials(k.experimentId, k.plannerId).at(0).error, "crashed 0");
}

/// A version-0 database (the schema before this one) holding trials stored twice, as two
/// benches on one database left them: trial 0 twice, trial 1 once, trial 2 as a crash then a
/// solution, each run with a progress row.
void makeVersion0Database(const std::string& path) {
  SqliteConnection c(path, true);
  c.exec(testing::readFile(LESPLAN_SCHEMA_V0_FILE));
  c.exec(
      "INSERT INTO experiments (id, name, timelimit, runcount, environment, progress_period) "
      "VALUES (1, 'x/potential-2d', 1.0, 3, 'potential-2d', 0.05);"
      "INSERT INTO plannerConfigs (id, name, settings) VALUES (1, 'p', '');"
      "INSERT INTO runs (id, experimentid, plannerid, trial, status, solved, best_cost, time) "
      "VALUES (1, 1, 1, 0, 6, 1, 5.0, 1.0), (2, 1, 1, 1, 6, 1, 6.0, 1.0), "
      "(3, 1, 1, 0, 6, 1, 7.0, 1.0), (4, 1, 1, 2, 7, 0, NULL, 1.0), "
      "(5, 1, 1, 2, 6, 1, 8.0, 1.0);"
      "INSERT INTO progress (runid, time, best_cost) VALUES (1, 0.05, 5), (2, 0.05, 6), "
      "(3, 0.05, 7), (4, 0.05, NULL), (5, 0.05, 8);");
}

// Two benches on one database stored every missing trial twice, and `report` counted 5 runs of
// 3. Opening such a database keeps one run per trial (the first that is not a crash), says how
// many it removed, and makes `runs` UNIQUE per trial.
TEST(BenchmarkDatabaseSharing, Version0DatabasesAreMigratedKeepingOneRunPerTrial) {
  TempDir dir("migrate");
  const std::string path = (dir / "old.db").string();
  makeVersion0Database(path);
  BenchmarkDatabase db(path, false);  // as `report` opens it
  ASSERT_EQ(db.migrationWarnings().size(), 1u);
  EXPECT_NE(db.migrationWarnings()[0].find("removed 2 duplicate run(s)"), std::string::npos)
      << db.migrationWarnings()[0];
  SqliteConnection& c = db.connection();
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 3);
  {
    SqliteStatement ids =
        c.prepare("SELECT GROUP_CONCAT(id, ',') FROM (SELECT id FROM runs ORDER BY id)");
    ASSERT_TRUE(ids.step());
    EXPECT_EQ(ids.columnText(0), "1,2,5");
  }
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM progress"), 3);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs WHERE retries = 0"), 3);
  EXPECT_EQ(count(c, "PRAGMA user_version"), BenchmarkDatabase::kSchemaVersion);
  EXPECT_THROW(c.exec("INSERT INTO runs (experimentid, plannerid, trial) VALUES (1, 1, 1)"), Error);
  const std::string md = writeReport(db, (dir / "report").string(), {});
  EXPECT_NE(md.find("| p | 3 | 100 % |"), std::string::npos) << md;

  // Opening it again finds nothing to migrate.
  BenchmarkDatabase again(path, true);
  EXPECT_TRUE(again.migrationWarnings().empty());
}

/// `lesplan merge ARGS...` of the built binary, logging to `log`; its exit status.
int merge(const std::vector<std::string>& args, const std::string& log) {
  // LESPLAN_CLI overrides the binary (the installed one: tests/install).
  std::vector<std::string> argv{
      std::getenv("LESPLAN_CLI") ? std::getenv("LESPLAN_CLI") : LESPLAN_CLI_PATH, "merge"};
  argv.insert(argv.end(), args.begin(), args.end());
  return testing::run(argv, log);
}

/// A file's bytes and modification time, to tell that nothing wrote it.
struct FileState {
  std::string bytes;
  std::filesystem::file_time_type mtime;
  explicit FileState(const std::string& path)
      : bytes(testing::readFile(path)), mtime(std::filesystem::last_write_time(path)) {}
  bool operator==(const FileState&) const = default;
};

/// Sets the file's modification time an hour back (a write in this test then changes it).
void backdate(const std::string& path) {
  std::filesystem::last_write_time(
      path, std::filesystem::file_time_type::clock::now() - std::chrono::hours(1));
}

// `merge` of a writable version-0 database deleted its duplicate runs and migrated it in place.
// Inputs are read-only: the file keeps its bytes and mtime, and the output holds one run per
// trial (the first that is not a crash) with their progress.
TEST(BenchmarkDatabaseSharing, MergeLeavesAWritableOldInputAsItIs) {
  TempDir dir("merge_old");
  const std::string old = (dir / "old.db").string();
  makeVersion0Database(old);
  backdate(old);
  const FileState before(old);
  const std::string all = (dir / "all.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(merge({old, "-o", all}, log), 0) << testing::readFile(log);
  EXPECT_TRUE(FileState(old) == before) << "merge wrote its input";
  EXPECT_FALSE(std::filesystem::exists(old + "-journal"));
  SqliteConnection c(old, SqliteConnection::Mode::kReadOnly);
  EXPECT_EQ(count(c, "PRAGMA user_version"), 0);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 5);
  BenchmarkDatabase out(all, false);
  EXPECT_EQ(count(out.connection(), "SELECT COUNT(*) FROM runs"), 3);
  EXPECT_EQ(count(out.connection(), "SELECT COUNT(*) FROM progress"), 3);
  EXPECT_EQ(count(out.connection(), "SELECT COUNT(*) FROM runs WHERE trial = 2 AND status = 6"), 1);
  EXPECT_EQ(count(out.connection(), "SELECT COUNT(*) FROM runs WHERE trial = 0 AND best_cost = 5"),
            1);
  EXPECT_NE(testing::readFile(log).find("skipped 2 run(s)"), std::string::npos)
      << testing::readFile(log);
}

// An input that is the output file (by its name, or through a hard link) is a usage error
// before anything is written.
TEST(BenchmarkDatabaseSharing, MergeRefusesAnInputThatIsTheOutput) {
  TempDir dir("merge_self");
  const std::string db = (dir / "a.db").string();
  makeVersion0Database(db);
  const std::string link = (dir / "link.db").string();
  std::filesystem::create_hard_link(db, link);
  backdate(db);
  const FileState before(db);
  const std::string log = (dir / "log.txt").string();
  for (const std::string& output : {db, link}) {
    EXPECT_EQ(merge({db, "-o", output}, log), 2) << testing::readFile(log);
    EXPECT_NE(testing::readFile(log).find("is the output too"), std::string::npos)
        << testing::readFile(log);
    EXPECT_TRUE(FileState(db) == before) << output;
  }
}

TEST(BenchmarkDatabaseSharing, ANewerSchemaVersionIsRefused) {
  TempDir dir("newer");
  const std::string path = (dir / "b.db").string();
  { BenchmarkDatabase db(path, true); }
  {
    SqliteConnection c(path, false);
    c.exec("PRAGMA user_version = 99");
  }
  const std::string e = lesplan::testing::errorOf([&] { BenchmarkDatabase db(path, false); });
  EXPECT_NE(e.find("schema version 99; this lesplan reads version " +
                   std::to_string(BenchmarkDatabase::kSchemaVersion) + " and older"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace lesplan::bench
