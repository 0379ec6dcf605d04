// Runs are never lost: a restart from a checkpoint ends with the same particle state as the
// uninterrupted run, bit for bit with the same thread count, and so does a run killed mid-write.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "apps/case/case_builder.hpp"
#include "apps/case/run_case.hpp"
#include "core/run/io/atomic_file.hpp"
#include "core/run/io/checkpoint.hpp"
#include "tests/output_files.hpp"

using namespace geosph;
using testing_support::expect_same_state;
using testing_support::without_run_id;
namespace fs = std::filesystem;
using testing_support::checkpoints_in;
using testing_support::read_text;
using testing_support::sheet_pile;

namespace {
const std::vector<std::string> coarse = {"particles.dx=0.04", "output.frame_interval=0.05",
                                         "output.checkpoint_interval=0.1",
                                         "output.checkpoints_kept=10"};

World<2> load(const fs::path& checkpoint, const std::string& file = sheet_pile,
              const std::vector<std::string>& overrides = {"particles.dx=0.04"}) {
  return testing_support::load_checkpoint(checkpoint, file, overrides);
}

CaseOutcome run_sheet_pile(const std::string& out, double end, const std::string& restart = {}) {
  CaseRequest rq;
  rq.file = sheet_pile;
  rq.overrides = coarse;
  rq.overrides.push_back("time.end=" + std::to_string(end));
  rq.out_dir = out;
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  rq.threads = 2;
  rq.restart = restart;
  return run_case(rq);
}
}  // namespace

TEST(Restart, ContinuesBitForBitAndKeepsTheOutputs) {
  const std::string a = (fs::path(testing::TempDir()) / "geosph_restart_a").string();
  const std::string b = (fs::path(testing::TempDir()) / "geosph_restart_b").string();
  fs::remove_all(a);
  fs::remove_all(b);
  const auto full = run_sheet_pile(a, 0.3);
  const auto cps = checkpoints_in(a);
  ASSERT_GE(cps.size(), 3u);
  // Restart from the first interval checkpoint, in a copy of the output folder.
  fs::copy(a, b, fs::copy_options::recursive);
  const auto resumed =
      run_sheet_pile(b, 0.3, (fs::path(b) / "checkpoints" / cps.front().filename()).string());
  expect_same_state(load(cps.back()), load(checkpoints_in(b).back()));
  EXPECT_EQ(full.report.steps, resumed.report.steps);
  EXPECT_LT(resumed.report.steps_this_run, full.report.steps_this_run);
  EXPECT_EQ(read_text(fs::path(a) / "probes.csv"), read_text(fs::path(b) / "probes.csv"));
  EXPECT_EQ(without_run_id(read_text(fs::path(a) / "sheet_pile.pvd")),
            without_run_id(read_text(fs::path(b) / "sheet_pile.pvd")));
  EXPECT_EQ(full.results.at("pile_crossings"), resumed.results.at("pile_crossings"));
}

namespace {
// Runs a shipped case to its end with checkpoints, restarts a copy from its first checkpoint
// and expects the same final state (every field) and the same probes.
void expect_restart_bit_for_bit(const std::string& rel, const std::vector<std::string>& set,
                                const std::string& dx, const std::string& tag) {
  const std::string file = std::string(GEOSPH_SOURCE_DIR) + "/cases/" + rel;
  const std::string a = (fs::path(testing::TempDir()) / ("geosph_restart_" + tag + "_a")).string();
  const std::string b = (fs::path(testing::TempDir()) / ("geosph_restart_" + tag + "_b")).string();
  fs::remove_all(a);
  fs::remove_all(b);
  CaseRequest rq;
  rq.file = file;
  rq.overrides = set;
  rq.overrides.push_back(dx);
  rq.out_dir = a;
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  rq.threads = 2;
  const auto full = run_case(rq);
  const auto cps = checkpoints_in(a);
  ASSERT_GE(cps.size(), 3u);
  fs::copy(a, b, fs::copy_options::recursive);
  rq.out_dir = b;
  rq.restart = (fs::path(b) / "checkpoints" / cps.front().filename()).string();
  const auto resumed = run_case(rq);
  expect_same_state(load(cps.back(), file, {dx}), load(checkpoints_in(b).back(), file, {dx}));
  EXPECT_LT(resumed.report.steps_this_run, full.report.steps_this_run);
  EXPECT_EQ(read_text(fs::path(a) / "probes.csv"), read_text(fs::path(b) / "probes.csv"));
}
}  // namespace

// A soil run (column collapse, coarse) continues bit for bit too: stress, its previous level,
// displacement, the law's plastic strain and the energy record are all in the checkpoint (and
// the forces by kind of the first step's rates come from evaluating them again), with the
// case's symplectic scheme and with Verlet (not under AddressSanitizer, to keep CI's time: the
// restart code is the same).
TEST(Restart, SoilRunContinuesBitForBit) {
  for (const std::string scheme : {"symplectic", "verlet"}) {
    if (testing_support::kUnderAddressSanitizer && scheme == "verlet") continue;
    expect_restart_bit_for_bit(
        "column_collapse/column_collapse.yaml",
        {"time.end=0.03", "output.frame_interval=0.01", "output.checkpoint_interval=0.01",
         "output.checkpoints_kept=10", "time.scheme=" + scheme},
        "particles.dx=0.005", "soil_" + scheme);
  }
}

// A coupled soil-water run (submerged soil, coarse) continues bit for bit: the water's partial
// densities, the porosity and the drag of the coming step come back from the checkpoint (the
// momentum-conserving solve's pairs from evaluating the rates again). Under AddressSanitizer the
// default drag update only, to keep CI's time: the other two variants' restart code is the same,
// and their pair loops run there in tests/test_pair_drag_solve.cpp and test_water_pairs.cpp.
TEST(Restart, SeepageRunContinuesBitForBit) {
  for (const std::string drag : {"frozen_partner", "momentum_conserving"}) {
    if (testing_support::kUnderAddressSanitizer && drag != "frozen_partner") continue;
    expect_restart_bit_for_bit(
        "submerged_soil/submerged_soil.yaml",
        {"time.end=0.15", "output.frame_interval=0.05", "output.checkpoint_interval=0.05",
         "output.checkpoints_kept=10", "couplings.seepage.implicit_drag=" + drag},
        "particles.dx=0.04", "seepage_" + drag);
  }
  if (testing_support::kUnderAddressSanitizer) return;
  // The mixture-flux continuity rescales the partial density by the porosity's change since the
  // last evaluation: the checkpoint's porosity must be the one that evaluation left.
  expect_restart_bit_for_bit(
      "submerged_soil/submerged_soil.yaml",
      {"time.end=0.15", "output.frame_interval=0.05", "output.checkpoint_interval=0.05",
       "output.checkpoints_kept=10", "phases.water.pore_continuity=mixture_flux"},
      "particles.dx=0.04", "seepage_mixture_flux");
}

// Unsaturated flow (the Richards coupling on a rigid soil) continues bit for bit: the water
// content is the state; the pressure head and the wall images follow from it.
TEST(Restart, RichardsRunContinuesBitForBit) {
  expect_restart_bit_for_bit(
      "infiltration_srivastava_yeh/infiltration_srivastava_yeh.yaml",
      {"time.end=3000", "output.frame_interval=1000", "output.checkpoint_interval=1000",
       "output.checkpoints_kept=10", "couplings.0.inflow.0.min=[-1, 0.99]"},
      "particles.dx=0.01", "richards");
}

TEST(Restart, WrongCheckpointIsAClearError) {
  const std::string out = (fs::path(testing::TempDir()) / "geosph_restart_bad").string();
  fs::create_directories(out);
  const std::string junk = (fs::path(out) / "junk.h5").string();
  std::ofstream(junk) << "not hdf5";
  try {
    run_sheet_pile(out, 0.1, junk);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a readable HDF5 checkpoint"), std::string::npos)
        << e.what();
  }
}

namespace {
// A copy of a checkpoint with one thing changed through HDF5.
fs::path damaged(const fs::path& cp, const std::string& tag,
                 const std::function<void(hid_t file, hid_t water)>& change) {
  const fs::path out = cp.parent_path() / ("damaged_" + tag + ".h5");
  fs::copy_file(cp, out, fs::copy_options::overwrite_existing);
  hid_t f = H5Fopen(out.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  hid_t g = H5Gopen2(f, "layers/water", H5P_DEFAULT);
  change(f, g);
  H5Gclose(g);
  H5Fclose(f);
  return out;
}
void set_attribute(hid_t obj, const char* name, double v) {
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
}
std::string restart_error(const std::string& out, const fs::path& cp) {
  try {
    run_sheet_pile(out, 0.2, cp.string());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

// A checkpoint is checked before use: its clock, counts, array lengths, a checksum of its data
// and the case it was written by (a longer run, more outputs or other probes may continue it;
// other physics only with --force, which summary.json then reports).
TEST(Restart, DamagedOrForeignCheckpointsAreRefusedSayingWhatIsWrong) {
  const std::string a = (fs::path(testing::TempDir()) / "geosph_restart_checked").string();
  fs::remove_all(a);
  run_sheet_pile(a, 0.1);
  const fs::path cp = checkpoints_in(a).front();
  EXPECT_NO_THROW(run_sheet_pile(a, 0.2, cp.string()));  // longer than the checkpoint's run: fine

  const fs::path halo =
      damaged(cp, "halo", [](hid_t, hid_t g) { set_attribute(g, "halo_count", 1e12); });
  EXPECT_NE(restart_error(a, halo).find("halo_count"), std::string::npos) << restart_error(a, halo);
  const fs::path clock =
      damaged(cp, "clock", [](hid_t f, hid_t) { set_attribute(f, "t", -1e300); });
  EXPECT_NE(restart_error(a, clock).find("is not a time"), std::string::npos);
  const fs::path shorter = damaged(cp, "short", [](hid_t, hid_t g) {
    H5Ldelete(g, "m", H5P_DEFAULT);
    hsize_t dims[2] = {3, 1};
    const double m[3] = {1, 1, 1};
    hid_t space = H5Screate_simple(2, dims, nullptr);
    hid_t ds = H5Dcreate2(g, "m", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m);
    H5Dclose(ds);
    H5Sclose(space);
  });
  EXPECT_NE(restart_error(a, shorter).find("m has 3 x 1 numbers"), std::string::npos)
      << restart_error(a, shorter);
  // One flipped byte inside the data of the water's positions.
  haddr_t offset = 0;
  {
    hid_t f = H5Fopen(cp.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t ds = H5Dopen2(f, "layers/water/x", H5P_DEFAULT);
    hsize_t chunk_offset[2];
    unsigned mask = 0;
    hsize_t size = 0;
    hid_t space = H5Dget_space(ds);
    ASSERT_GE(H5Dget_chunk_info(ds, space, 0, chunk_offset, &mask, &offset, &size), 0);
    ASSERT_GT(size, 200u);
    H5Sclose(space);
    H5Dclose(ds);
    H5Fclose(f);
  }
  const fs::path flipped = cp.parent_path() / "damaged_byte.h5";
  fs::copy_file(cp, flipped, fs::copy_options::overwrite_existing);
  {
    std::fstream io(flipped, std::ios::in | std::ios::out | std::ios::binary);
    io.seekg(static_cast<std::streamoff>(offset + 100));
    char c = 0;
    io.read(&c, 1);
    c = static_cast<char>(c ^ 0x10);
    io.seekp(static_cast<std::streamoff>(offset + 100));
    io.write(&c, 1);
  }
  EXPECT_NE(restart_error(a, flipped).find("checksum"), std::string::npos)
      << restart_error(a, flipped);

  // Other physics: refused, naming the key; with force, continued and said.
  CaseRequest rq;
  rq.file = sheet_pile;
  rq.overrides = coarse;
  rq.overrides.insert(rq.overrides.end(), {"time.end=0.2", "phases.water.viscosity.alpha=0.07"});
  rq.out_dir = a;
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  rq.restart = cp.string();
  try {
    run_case(rq);
    ADD_FAILURE() << "a changed case continued";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("phases.0.viscosity.alpha: 0.07 (checkpoint: 0.05)"),
              std::string::npos)
        << e.what();
  }
  rq.force = true;
  run_case(rq);
  EXPECT_NE(read_text(fs::path(a) / "summary.json").find("\"restart_forced_past\""),
            std::string::npos);
}

// A write that fails (the frame's temporary file is /dev/full: "No space left on device") stops the
// run naming the file, the reason and the last good checkpoint, renames nothing half-written into
// place, and the run continues from that checkpoint bit for bit.
TEST(Restart, FailedWriteStopsTheRunAndItContinuesFromTheLastCheckpoint) {
  const std::string a = (fs::path(testing::TempDir()) / "geosph_full_disk").string();
  const std::string whole = (fs::path(testing::TempDir()) / "geosph_full_disk_whole").string();
  fs::remove_all(a);
  fs::remove_all(whole);
  fs::create_directories(a);
  const fs::path trap = fs::path(a) / "sheet_pile_water_00003.vtp.tmp";
  fs::create_symlink("/dev/full", trap);
  std::string message;
  try {
    run_sheet_pile(a, 0.3);
  } catch (const WriteError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("sheet_pile_water_00003.vtp.tmp: No space left on device"),
            std::string::npos)
      << message;
  const auto at = message.find("the last good checkpoint is ");
  ASSERT_NE(at, std::string::npos) << message;
  const std::string last = message.substr(at + 28);
  EXPECT_TRUE(fs::exists(last)) << last;
  EXPECT_FALSE(fs::exists(fs::path(a) / "sheet_pile_water_00003.vtp"));
  EXPECT_FALSE(fs::exists(fs::path(a) / "summary.json"));
  EXPECT_FALSE(fs::is_symlink(trap));  // the partial file is removed, not renamed into place
  run_sheet_pile(a, 0.3, last);
  run_sheet_pile(whole, 0.3);
  EXPECT_EQ(read_text(fs::path(a) / "probes.csv"), read_text(fs::path(whole) / "probes.csv"));
  expect_same_state(load(checkpoints_in(whole).back()), load(checkpoints_in(a).back()));
}

TEST(Restart, KilledRunRestartsFromItsLastCheckpoint) {
  const std::string geosph = GEOSPH_BINARY;
  const std::string killed = (fs::path(testing::TempDir()) / "geosph_killed").string();
  const std::string whole = (fs::path(testing::TempDir()) / "geosph_whole").string();
  fs::remove_all(killed);
  fs::remove_all(whole);
  std::string args = " --quiet --threads 2";
  for (const auto& o : coarse) args += " --set " + o;
  args +=
      " --set time.end=0.5 --set output.checkpoint_interval=0.05 --set output.frame_interval=0.02";
  // Kill -9 while it writes frames and checkpoints.
  // Waits for a few checkpoints, then kills the run wherever it is.
  const std::string script =
      "bash -c '" + geosph + " run " + sheet_pile + args + " --out " + killed +
      " & pid=$!; for i in $(seq 2400); do n=$(ls " + killed +
      "/checkpoints/*.h5 2>/dev/null | wc -l); [ $n -ge 4 ] && break; sleep 0.05; done;"
      " kill -9 $pid; wait $pid; exit 0'";
  ASSERT_EQ(std::system(script.c_str()), 0);
  ASSERT_FALSE(fs::exists(fs::path(killed) / "summary.json")) << "the run finished before the kill";
  // Every checkpoint under its final name is whole (a partial one is only ever a .tmp).
  const auto cps = checkpoints_in(killed);
  ASSERT_FALSE(cps.empty());
  for (const auto& c : cps) EXPECT_NO_THROW(load(c)) << c;
  const std::string log = (fs::path(testing::TempDir()) / "geosph_killed.log").string();
  ASSERT_EQ(std::system((geosph + " run " + sheet_pile + args + " --out " + killed + " --restart " +
                         cps.back().string() + " > " + log + " 2>&1")
                            .c_str()),
            0)
      << read_text(log);
  ASSERT_EQ(std::system((geosph + " run " + sheet_pile + args + " --out " + whole).c_str()), 0);
  expect_same_state(load(checkpoints_in(whole).back()), load(checkpoints_in(killed).back()));
  EXPECT_EQ(read_text(fs::path(whole) / "probes.csv"), read_text(fs::path(killed) / "probes.csv"));
}

TEST(Restart, InterruptSavesACheckpointAndSaysHowToContinue) {
  const std::string geosph = GEOSPH_BINARY;
  const std::string out = (fs::path(testing::TempDir()) / "geosph_sigint").string();
  const std::string log = (fs::path(testing::TempDir()) / "geosph_sigint.log").string();
  fs::remove_all(out);
  const std::string script = "bash -c '" + geosph + " run " + sheet_pile +
                             " --quiet --set particles.dx=0.04 --set time.end=5 --out " + out +
                             " 2> " + log + " & pid=$!; for i in $(seq 600); do [ -e " + out +
                             "/probes.csv ] && break; sleep 0.05;"
                             " done; sleep 0.3; kill -INT $pid; wait $pid; echo $? > " +
                             log + ".rc'";
  ASSERT_EQ(std::system(script.c_str()), 0);
  EXPECT_EQ(read_text(log + ".rc"), "130\n");
  const std::string msg = read_text(log);
  EXPECT_NE(msg.find("interrupted by signal 2"), std::string::npos) << msg;
  const auto at = msg.find("--restart ");
  ASSERT_NE(at, std::string::npos) << msg;
  std::string path = msg.substr(at + 10);
  path = path.substr(0, path.find_first_of("\n "));
  EXPECT_TRUE(fs::exists(path)) << path;
  EXPECT_NO_THROW(load(path));
  EXPECT_TRUE(fs::exists(fs::path(out) / "sheet_pile.h5"));  // closed and renamed on the way out
}
