// What a run leaves behind: names and formats other tools read, and the command line's contract.
#include <fnmatch.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "apps/case/run_case.hpp"
#include "tests/output_files.hpp"

using namespace geosph;
namespace fs = std::filesystem;
using testing_support::read_text;
using testing_support::sheet_pile;

TEST(Outputs, RunWritesParaViewHdf5ProbesAndSummary) {
  CaseRequest rq;
  rq.file = sheet_pile;
  rq.overrides = {"particles.dx=0.04", "time.end=0.2", "output.frame_interval=0.1"};
  rq.out_dir = (fs::path(testing::TempDir()) / "geosph_outputs").string();
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  fs::remove_all(rq.out_dir);
  const auto out = run_case(rq);
  const fs::path d(rq.out_dir);
  EXPECT_TRUE(fs::exists(d / "sheet_pile.pvd"));
  EXPECT_TRUE(fs::exists(d / "sheet_pile.h5"));
  EXPECT_TRUE(fs::exists(d / "sheet_pile_water_00000.vtp"));
  EXPECT_TRUE(fs::exists(d / "sheet_pile_pile_00002.vtp"));
  EXPECT_TRUE(fs::exists(d / "sheet_pile.resolved.yaml"));
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  // Each layer's frames glob alone as <case>_<layer>_?????.vtp, and every frame is one layer's.
  std::size_t globbed = 0, frames = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    if (e.path().extension() != ".vtp") continue;
    ++frames;
    int layers = 0;
    for (const char* layer : {"water", "tank", "pile"})
      layers += fnmatch(("sheet_pile_" + std::string(layer) + "_?????.vtp").c_str(),
                        e.path().filename().c_str(), 0) == 0;
    EXPECT_EQ(layers, 1) << e.path();
    globbed += layers;
  }
  EXPECT_EQ(globbed, frames);
  EXPECT_EQ(frames, 9u);  // three layers, frames at 0, 0.1 and 0.2 s
  const std::string pvd = read_text(d / "sheet_pile.pvd");
  EXPECT_NE(pvd.find("<DataSet timestep=\"0\" part=\"0\" file=\"sheet_pile_water_00000.vtp\"/>"),
            std::string::npos);
  const std::string csv = read_text(d / "probes.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,level_left,level_right,volume,escaped");
  const std::string summary = read_text(d / "summary.json");
  for (const char* key :
       {"\"particles\"", "\"steps\"", "\"wall_seconds\"", "\"particle_steps_per_second\"",
        "\"results\"", "\"level_difference\"", "\"pile_crossings\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  EXPECT_GT(out.report.steps, 0u);
  // Every file names the run that wrote it (probes.csv keeps its plain header: t,<probes>).
  const auto id_at = summary.find("\"run_id\": \"") + 11;
  const std::string run_id = summary.substr(id_at, summary.find('"', id_at) - id_at);
  ASSERT_FALSE(run_id.empty());
  EXPECT_NE(pvd.find("<!-- geosph run " + run_id + " -->"), std::string::npos) << pvd;
  vtkNew<vtkXMLPolyDataReader> frame;
  frame->SetFileName((d / "sheet_pile_water_00002.vtp").c_str());
  frame->Update();
  vtkAbstractArray* frame_run = frame->GetOutput()->GetFieldData()->GetAbstractArray("run_id");
  ASSERT_NE(frame_run, nullptr);
  EXPECT_EQ(frame_run->GetVariantValue(0).ToString(), run_id);
  EXPECT_NE(read_text(d / "sheet_pile.h5").find(run_id), std::string::npos);
  for (const auto& e : fs::directory_iterator(d / "checkpoints"))
    EXPECT_NE(read_text(e.path()).find(run_id), std::string::npos) << e.path();
  // The memory estimate a case is admitted by, beside the peak the run took.
  EXPECT_NE(summary.find("\"memory_estimate_bytes\""), std::string::npos);
  EXPECT_NE(summary.find("\"peak_memory_bytes\""), std::string::npos);
  const std::string resolved = read_text(d / "sheet_pile.resolved.yaml");
  EXPECT_NE(resolved.find("particles.dx: 0.04"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("phases.0.xsph: 0.001"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("time.sort_interval: 25  # default"), std::string::npos) << resolved;
}

// Output times are counted on the grid k * interval, and an interval the run cannot pass (below
// ulp(t)) still moves on; an interval asked for below the time step is an input error naming
// the key, a default one is raised to the step.
TEST(Outputs, IntervalsAreCountedAndNotBelowTheTimeStep) {
  EXPECT_DOUBLE_EQ(next_multiple(0.3, 0.1), 0.4);
  EXPECT_DOUBLE_EQ(next_multiple(0.35, 0.1), 0.4);
  EXPECT_DOUBLE_EQ(next_multiple(1000.0, 0.001), 1000.001);
  EXPECT_GT(next_multiple(0.01, 1e-300), 0.01);
  CaseRequest rq;
  rq.file = sheet_pile;
  rq.out_dir = (fs::path(testing::TempDir()) / "geosph_intervals").string();
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  for (const std::string key : {"frame_interval", "probe_interval", "checkpoint_interval"}) {
    rq.overrides = {"particles.dx=0.04", "time.end=0.01", "output." + key + "=1e-17"};
    try {
      run_case(rq);
      ADD_FAILURE() << key << " below the time step was taken";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--set output." + key), std::string::npos) << what;
      EXPECT_NE(what.find("below the time step"), std::string::npos) << what;
    }
  }
  rq.overrides = {"particles.dx=0.04", "time.end=1e-4"};  // default intervals of 2e-6 s and less
  const auto r = run_case(rq);
  EXPECT_EQ(r.report.series.t.size(), r.report.steps + 1);  // a probe row every step
}

TEST(Outputs, ResultsDoNotDependOnTheThreadCount) {
  auto final_state = [](int threads) {
    CaseRequest rq;
    rq.file = sheet_pile;
    rq.overrides = {"particles.dx=0.04", "time.end=0.3", "output.vtk=false", "output.hdf5=false"};
    rq.out_dir =
        (fs::path(testing::TempDir()) / ("geosph_threads_" + std::to_string(threads))).string();
    rq.quiet = true;
    rq.overwrite = true;  // the folder of an earlier test run
    rq.threads = threads;
    return run_case(rq);
  };
  const auto one = final_state(1), two = final_state(2);
  EXPECT_EQ(one.report.steps, two.report.steps);
  for (const auto& [k, v] : one.results) EXPECT_EQ(v, two.results.at(k)) << k;
  EXPECT_EQ(read_text(fs::path(one.out_dir) / "probes.csv"),
            read_text(fs::path(two.out_dir) / "probes.csv"));
}

TEST(CommandLine, ExitCodesAndMessages) {
  const std::string geosph = GEOSPH_BINARY;
  const std::string log = (fs::path(testing::TempDir()) / "geosph_cli.log").string();
  auto run = [&](const std::string& args) {
    const int rc = std::system((geosph + " " + args + " > " + log + " 2>&1").c_str());
    return WEXITSTATUS(rc);
  };
  EXPECT_EQ(run("models"), 0);
  EXPECT_NE(read_text(log).find("tait"), std::string::npos);
  EXPECT_EQ(run("check " + sheet_pile), 0);
  EXPECT_EQ(run("check " + sheet_pile + " --set particles.dx=-1"), 2);
  EXPECT_NE(read_text(log).find("--set particles.dx: key 'particles.dx': expected a number > 0"),
            std::string::npos)
      << read_text(log);
  EXPECT_EQ(run("run"), 2);
  EXPECT_EQ(run("frobnicate"), 2);
  EXPECT_EQ(run("run " + sheet_pile + " --threads zero"), 2);
  EXPECT_EQ(run("run " + sheet_pile + " --threads 1.5"), 2);  // not taken as 1
  EXPECT_EQ(run("run " + sheet_pile + " --threads 10000"), 2);
  EXPECT_NE(read_text(log).find("from 1 to 4096, got '10000'"), std::string::npos)
      << read_text(log);
  EXPECT_EQ(run("check /dev/zero"), 2);  // read to the end of memory before
  EXPECT_NE(read_text(log).find("/dev/zero: the case is not a regular file"), std::string::npos);
  EXPECT_EQ(run("run /nonexistent.yaml"), 2);
  EXPECT_NE(read_text(log).find("/nonexistent.yaml: cannot open the case file"), std::string::npos);
  const std::string out = (fs::path(testing::TempDir()) / "geosph_cli_run").string();
  EXPECT_EQ(run("run " + sheet_pile + " --quiet --overwrite --out " + out +
                " --set particles.dx=0.04 --set time.end=0.05"),
            0);
  EXPECT_EQ(read_text(log), "");  // --quiet prints nothing
  EXPECT_TRUE(fs::exists(fs::path(out) / "summary.json"));
  // A run that blows up stops with a message naming the particle, and exits 1.
  EXPECT_EQ(
      run("run " + sheet_pile + " --quiet --overwrite --out " + out +
          " --set particles.dx=0.04 --set time.end=1 --set time.cfl=0.99 --set time.dt_max=0.01"
          " --set phases.water.eos.sound_speed=3"),
      1);
  const std::string stopped = read_text(log);
  EXPECT_NE(stopped.find("run stopped: step"), std::string::npos) << stopped;
  EXPECT_NE(stopped.find("layer 'water' particle id"), std::string::npos) << stopped;
  EXPECT_TRUE(fs::exists(fs::path(out) / "sheet_pile.h5"));  // the last frame, for inspection
  // geosph plot turns an output folder into PNGs.
  EXPECT_EQ(run("plot " + out + " --field density"), 0) << read_text(log);
  EXPECT_TRUE(fs::exists(fs::path(out) / "probes.png"));
  bool snapshot = false;
  for (const auto& e : fs::directory_iterator(out))
    snapshot = snapshot || e.path().filename().string().rfind("snapshot_", 0) == 0;
  EXPECT_TRUE(snapshot);
  EXPECT_EQ(run("plot /nonexistent-folder"), 2);
  const fs::path bad = fs::path(testing::TempDir()) / "geosph_bad_csv";
  fs::create_directories(bad);
  std::ofstream(bad / "probes.csv") << "t,level\n0,0.5\n0.1,oops\n";
  EXPECT_EQ(run("plot " + bad.string()), 2);  // a message, not a traceback
  EXPECT_NE(read_text(log).find("probes.csv:3:2: 'oops' is not a number"), std::string::npos)
      << read_text(log);
}

// A run owns its folder: a second run into it is refused unless it replaces (--overwrite) or
// continues (--restart) the first; a folder locked by a live run is refused naming that run, a
// lock left by a killed run is taken over; a run id in summary.json and resolved.yaml.
TEST(CommandLine, ARunOwnsItsOutputFolder) {
  const std::string geosph = GEOSPH_BINARY;
  const std::string log = (fs::path(testing::TempDir()) / "geosph_owner.log").string();
  const std::string out = (fs::path(testing::TempDir()) / "geosph_owner").string();
  fs::remove_all(out);
  const std::string args = "run " + sheet_pile + " --quiet --out " + out +
                           " --set particles.dx=0.04 --set time.end=0.02";
  auto run = [&](const std::string& extra) {
    return WEXITSTATUS(std::system((geosph + " " + args + extra + " > " + log + " 2>&1").c_str()));
  };
  ASSERT_EQ(run(""), 0) << read_text(log);
  const std::string first = read_text(fs::path(out) / "summary.json");
  EXPECT_NE(first.find("\"run_id\""), std::string::npos);
  EXPECT_EQ(read_text(fs::path(out) / "sheet_pile.resolved.yaml").rfind("# run ", 0), 0u);
  EXPECT_EQ(run(""), 2);
  EXPECT_NE(read_text(log).find("holds an earlier run"), std::string::npos) << read_text(log);
  EXPECT_EQ(read_text(fs::path(out) / "summary.json"), first);  // untouched
  EXPECT_EQ(run(" --overwrite"), 0) << read_text(log);
  EXPECT_NE(read_text(fs::path(out) / "summary.json"), first);
  // A lock held by this (live) test process; then one whose process has ended.
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::ofstream(fs::path(out) / ".geosph.lock") << getpid() << " " << host << " some-run\n";
  EXPECT_EQ(run(" --overwrite"), 2);
  EXPECT_NE(read_text(log).find("in use by run some-run (pid " + std::to_string(getpid()) + ")"),
            std::string::npos)
      << read_text(log);
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  std::ofstream(fs::path(out) / ".geosph.lock", std::ios::trunc)
      << child << " " << host << " killed-run\n";
  EXPECT_EQ(run(" --overwrite"), 0) << read_text(log);
  EXPECT_FALSE(fs::exists(fs::path(out) / ".geosph.lock"));  // released at the end
}

// geosph-bench: one JSON line per thread count, the runs alternating, the fastest reported.
// Threads wait at barriers by sleeping unless the user chose a policy: spinning threads starve
// other processes on the same cores (docs/PERFORMANCE.md, the wait policy).
TEST(CommandLine, ThreadsWaitPassivelyUnlessTheUserChoseAPolicy) {
  const std::string geosph = GEOSPH_BINARY;
  const fs::path out = fs::path(testing::TempDir()) / "geosph_wait_policy";
  const std::string run = " run " + sheet_pile +
                          " --quiet --overwrite --threads 2 --set particles.dx=0.04 --set "
                          "time.end=0.01 --out " +
                          out.string();
  for (const auto& [env, policy] : {std::pair{"env -u OMP_WAIT_POLICY", "passive"},
                                    std::pair{"OMP_WAIT_POLICY=active", "active"},
                                    std::pair{"OMP_WAIT_POLICY=PASSIVE", "PASSIVE"}}) {
    ASSERT_EQ(std::system((std::string(env) + " " + geosph + run).c_str()), 0) << env;
    const std::string summary = read_text(out / "summary.json");
    EXPECT_NE(summary.find("\"omp_wait_policy\": \"" + std::string(policy) + "\""),
              std::string::npos)
        << env << "\n"
        << summary;
  }
}

TEST(CommandLine, BenchPrintsOneLinePerThreadCount) {
  const std::string bench = GEOSPH_BENCH_BINARY;
  const std::string log = (fs::path(testing::TempDir()) / "geosph_bench.log").string();
  const std::string dam_break = std::string(GEOSPH_SOURCE_DIR) + "/cases/bench/dam_break_2d.yaml";
  auto run = [&](const std::string& args) {
    return WEXITSTATUS(std::system((bench + " " + args + " > " + log + " 2>&1").c_str()));
  };
  ASSERT_EQ(run(dam_break + " --steps 3 --threads 1,2 --repeat 2 --set particles.dx=0.05"), 0);
  const std::vector<std::string> rows = testing_support::lines_of(read_text(log));
  ASSERT_EQ(rows.size(), 2u) << read_text(log);
  for (const char* key : {"\"particles\": ", "\"steps\": 3", "\"particle_steps_per_second\": ",
                          "\"moving_particle_steps_per_second\": ", "\"ns_per_pair\": ",
                          "\"bytes_per_particle\": ", "\"repeats\": 2", "\"speedup_over_first\": "})
    for (const auto& row : rows)
      EXPECT_NE(row.find(key), std::string::npos) << key << " in " << row;
  EXPECT_NE(rows[0].find("\"threads\": 1"), std::string::npos);
  EXPECT_NE(rows[1].find("\"threads\": 2"), std::string::npos);
  EXPECT_NE(rows[0].find("\"speedup_over_first\": 1.000"), std::string::npos);
  EXPECT_EQ(run(dam_break + " --threads 0"), 2);
  EXPECT_EQ(run(dam_break + " --threads one"), 2);
  EXPECT_EQ(run(dam_break + " --repeat 0"), 2);
  EXPECT_EQ(run("/nonexistent.yaml"), 2);
  EXPECT_NE(read_text(log).find("/nonexistent.yaml"), std::string::npos);
}

// The memory a case is admitted by bounds what its run takes, and not by much: the growth of
// the process's peak over a short run with frames, checkpoints and the .h5 (131,018 particles).
TEST(Outputs, MemoryEstimateBoundsTheRunsPeak) {
  if (testing_support::kUnderAddressSanitizer)
    GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine are not the run's";
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  CaseRequest rq;
  rq.file = std::string(GEOSPH_SOURCE_DIR) + "/cases/bench/soil_collapse_2d.yaml";
  rq.overrides = {"particles.dx=0.002", "time.end=1e-4", "output.frame_interval=4e-5"};
  rq.out_dir = (fs::path(testing::TempDir()) / "geosph_memory").string();
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  rq.threads = 1;
  const auto out = run_case(rq);
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  const double grown = (after.ru_maxrss - before.ru_maxrss) * 1024.0;
  const std::string summary = read_text(fs::path(rq.out_dir) / "summary.json");
  const auto at = summary.find("\"memory_estimate_bytes\": ") + 25;
  const double estimate = std::stod(summary.substr(at, summary.find(',', at) - at));
  EXPECT_GE(out.report.frames, 2);
  EXPECT_GE(estimate, grown);
  EXPECT_LE(estimate, 1.5 * grown);
}
