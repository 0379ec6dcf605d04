// Runs a simulation to its end time: probes to probes.csv, frames to .vtp/.pvd and .h5,
// checkpoints at an interval and on SIGINT/SIGTERM, restarts from a checkpoint, a progress
// line, and a last frame for inspection when the run blows up.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/run/io/atomic_file.hpp"
#include "core/run/io/checkpoint.hpp"
#include "core/run/io/hdf5_writer.hpp"
#include "core/run/io/vtk_writer.hpp"
#include "core/run/probes/probe.hpp"
#include "core/run/results.hpp"
#include "core/simulation.hpp"

namespace geosph {

struct RunOptions {
  std::string out_dir;
  std::string case_name;
  std::string run_id;         // written into every frame and collection (empty: none)
  std::string case_text;      // the case as given (after --set)
  std::string resolved_text;  // every key with the value used, defaults included
  double end_time = 1.0;
  double frame_interval = 0.1;
  double probe_interval = 0.01;
  double checkpoint_interval = 0.0;  // 0: only at the end and on a signal
  // Where the case sets each interval ("file:line:column: key"), for the error that an interval
  // below the time step gets; empty where the interval is a default (then raised to the step).
  std::string frame_interval_at, probe_interval_at, checkpoint_interval_at;
  int checkpoints_kept = 3;
  bool vtk = true;
  bool hdf5 = true;
  bool quiet = false;
  double progress_seconds = 10.0;  // a plain line this often when not on a terminal
  std::string restart_file;        // continue from this checkpoint
  bool force = false;              // continue it even where the case differs from its own
};

struct RunReport {
  std::size_t steps = 0;           // steps of the whole run, restarts included
  std::size_t steps_this_run = 0;  // steps taken by this invocation
  double wall_seconds = 0.0;
  std::size_t particles = 0;
  ProbeSeries series;
  int frames = 0;
  std::string last_checkpoint;
  std::string forced_restart;      // what differed from the checkpoint's case, where forced
  std::vector<std::string> notes;  // the components' start notes (a new run's)
};

// Thrown after a SIGINT or SIGTERM once the state is saved.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The first whole multiple of the interval after t (within 1e-12 s): counted, not summed, so no
// interval can stall below ulp(t) and the outputs stay on the grid k * interval.
inline double next_multiple(double t, double interval) {
  double next = (std::floor((t + 1e-12) / interval) + 1.0) * interval;
  if (next <= t + 1e-12) next += interval;  // the division rounded down
  return std::max(next, std::nextafter(t, INFINITY));
}

namespace detail {
inline volatile std::sig_atomic_t stop_signal = 0;
inline void on_signal(int sig) {
  stop_signal = sig;
}
}  // namespace detail

template <int D>
class Runner {
 public:
  Runner(Simulation<D>& sim, const std::vector<std::unique_ptr<Probe<D>>>& probes, RunOptions opt)
      : sim_(sim), probes_(probes), opt_(std::move(opt)) {}

  RunReport run() {
    namespace fs = std::filesystem;
    auto& w = sim_.world;
    // A distributed run's outputs come from its first rank, which gathers the world for them.
    root_ = !w.distribution || w.distribution->rank() == 0;
    if (!root_) opt_.quiet = true;
    if (root_) fs::create_directories(opt_.out_dir);
    base_ = (fs::path(opt_.out_dir) / opt_.case_name).string();
    for (const auto& p : probes_) report_.series.names.push_back(p->name());
    report_.series.values.resize(probes_.size());
    report_.particles = w.particle_count();
    const bool restart = !opt_.restart_file.empty();
    if (restart) {
      resume();
    } else {
      start_outputs();
      sim_.initialize();
      for (const auto& c : sim_.components)
        for (const auto& text : c->start_notes(w)) {
          report_.notes.push_back(text);
          if (!opt_.quiet) std::fprintf(stderr, "geosph: note: %s\n", text.c_str());
        }
      sample();
      frame();
      next_probe_ = opt_.probe_interval;
      next_frame_ = opt_.frame_interval;
      next_checkpoint_ = opt_.checkpoint_interval > 0 ? opt_.checkpoint_interval : INFINITY;
    }
    check_intervals(w.dt);

    const auto start = std::chrono::steady_clock::now();
    last_progress_ = start;
    t_start_ = w.t;
    detail::stop_signal = 0;
    auto old_int = std::signal(SIGINT, detail::on_signal);
    auto old_term = std::signal(SIGTERM, detail::on_signal);
    struct Restore {
      decltype(old_int) i, t;
      ~Restore() {
        std::signal(SIGINT, i);
        std::signal(SIGTERM, t);
      }
    } restore{old_int, old_term};
    try {
      while (w.t < opt_.end_time - 1e-12) {
        sim_.step();
        ++report_.steps_this_run;
        if (w.t >= next_probe_ - 1e-12) {
          sample();
          next_probe_ = next_multiple(w.t, opt_.probe_interval);
        }
        if (w.t >= next_frame_ - 1e-12) {
          frame();
          next_frame_ = next_multiple(w.t, opt_.frame_interval);
        }
        if (w.t >= next_checkpoint_ - 1e-12) {
          next_checkpoint_ = next_multiple(w.t, opt_.checkpoint_interval);
          checkpoint();
        }
        progress(start, false);
        // Every rank stops at the same step, where any of them was signalled.
        const double signalled = w.max_over_ranks(static_cast<double>(detail::stop_signal));
        if (signalled > 0) {
          detail::stop_signal = static_cast<int>(signalled);
          checkpoint();
          finish();
          std::ostringstream os;
          os << "interrupted by signal " << detail::stop_signal << " at step " << w.step
             << ", t = " << w.t << " s; continue with --restart " << report_.last_checkpoint;
          throw Interrupted(os.str());
        }
      }
    } catch (const Interrupted&) {
      throw;
    } catch (const WriteError& e) {
      // Nothing more is written (the next write would fail too); say where to continue from.
      try {
        finish();
      } catch (...) {
      }
      if (!opt_.quiet) std::fprintf(stderr, "\n");
      throw WriteError(std::string(e.what()) + "; the run stopped at step " +
                       std::to_string(w.step) + ", t = " + std::to_string(w.t) + " s; " +
                       (report_.last_checkpoint.empty()
                            ? "no checkpoint was written"
                            : "the last good checkpoint is " + report_.last_checkpoint));
    } catch (...) {
      // Keep what the run reached for inspection, then report the failure (not where the other
      // ranks of a distributed run may not be there to gather it).
      try {
        if (!w.distribution) frame();
        finish();
      } catch (...) {
      }
      if (!opt_.quiet) std::fprintf(stderr, "\n");
      throw;
    }
    if (report_.series.t.empty() || report_.series.t.back() < w.t) sample();
    checkpoint();
    progress(start, true);
    finish();
    report_.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report_.steps = w.step;
    return report_;
  }

 private:
  // An output asked for more often than every step is an input error; a default one is raised
  // to every step.
  void check_intervals(double dt) {
    auto check = [&](double& interval, const std::string& at) {
      if (!(interval > 0.0 && interval < dt)) return;
      if (at.empty()) {
        interval = dt;
        return;
      }
      std::ostringstream os;
      os << at << ": " << interval << " s is below the time step (" << dt
         << " s at the start): every step would be an output; give at least the time step";
      throw ConfigError(os.str());
    };
    check(opt_.frame_interval, opt_.frame_interval_at);
    check(opt_.probe_interval, opt_.probe_interval_at);
    check(opt_.checkpoint_interval, opt_.checkpoint_interval_at);
  }

  void start_outputs() {
    if (!root_) return;
    if (opt_.vtk) pvd_.emplace(base_ + ".pvd", opt_.run_id);
    if (opt_.hdf5)
      h5_ = std::make_unique<Hdf5Writer>(base_ + ".h5", opt_.case_text, opt_.resolved_text, D);
    errno = 0;
    csv_.open(csv_path(), std::ios::trunc);
    csv_ << header() << "\n";
    flush_csv();
  }

  // Restores the world and the schedule from a checkpoint; keeps the earlier outputs up to it.
  void resume() {
    auto& w = sim_.world;
    StateMap state;
    report_.forced_restart =
        read_checkpoint<D>(opt_.restart_file, w, state, physics_of(opt_.resolved_text), opt_.force);
    for (auto& c : sim_.components) c->load_state(state);
    auto get = [&](const std::string& k, double fallback) {
      const auto it = state.find(k);
      return it != state.end() && !it->second.empty() ? it->second[0] : fallback;
    };
    next_probe_ = get("runner.next_probe", w.t + opt_.probe_interval);
    next_frame_ = get("runner.next_frame", w.t + opt_.frame_interval);
    next_checkpoint_ = opt_.checkpoint_interval > 0
                           ? get("runner.next_checkpoint", w.t + opt_.checkpoint_interval)
                           : INFINITY;
    if (!std::isfinite(next_checkpoint_) && opt_.checkpoint_interval > 0)
      next_checkpoint_ = w.t + opt_.checkpoint_interval;
    if (state.count("runner.frame_times")) frame_times_ = state["runner.frame_times"];
    for (std::size_t l = 0; l < w.energy.size(); ++l) {
      const auto it = state.find("energy." + w.layers[l].name());
      if (w.energy[l].kept && it != state.end()) from_numbers(it->second, w.energy[l]);
    }
    report_.frames = static_cast<int>(frame_times_.size());
    if (w.distribution) w.distribution->balance(w);  // every rank read the whole checkpoint
    w.rebuild_neighbours();
    sim_.resume();
    if (!root_) return;

    // probes.csv: keep the rows up to the checkpoint, in memory too (for the results).
    std::vector<std::string> kept;
    std::ifstream in(csv_path());
    std::string line;
    if (in && std::getline(in, line) && line == header()) {
      while (std::getline(in, line)) {
        const std::vector<double> row = csv_numbers(line);
        if (row.size() != probes_.size() + 1 || row[0] > w.t + 1e-12) break;
        report_.series.t.push_back(row[0]);
        for (std::size_t k = 0; k < probes_.size(); ++k)
          report_.series.values[k].push_back(row[k + 1]);
        kept.push_back(line);
      }
    }
    in.close();
    std::string text = header() + "\n";
    for (const auto& k : kept) text += k + "\n";
    write_text_atomically(csv_path(), text);
    csv_.open(csv_path(), std::ios::app);

    if (opt_.vtk) {
      pvd_.emplace(base_ + ".pvd", opt_.run_id);
      for (std::size_t f = 0; f < frame_times_.size(); ++f)
        for (std::size_t l = 0; l < w.layers.size(); ++l)
          pvd_->add(frame_times_[f], static_cast<int>(l), vtp_name(l, static_cast<int>(f)));
      pvd_->write();
    }
    if (opt_.hdf5)
      h5_ =
          Hdf5Writer::resume(base_ + ".h5", opt_.case_text, opt_.resolved_text, D, report_.frames);
  }

  std::string csv_path() const {
    return (std::filesystem::path(opt_.out_dir) / "probes.csv").string();
  }
  std::string header() const {
    std::string h = "t";
    for (const auto& p : probes_) h += "," + p->name();
    return h;
  }
  std::string vtp_name(std::size_t layer, int f) const {
    std::ostringstream name;
    name << opt_.case_name << "_" << sim_.world.layers[layer].name() << "_" << std::setw(5)
         << std::setfill('0') << f << ".vtp";
    return name.str();
  }

  // The world the outputs read: a distributed run's gathered on its first rank (null elsewhere).
  World<D>* output_world() {
    auto& w = sim_.world;
    if (!w.distribution) return &w;
    gathered_ = w.distribution->gather(w);
    return root_ ? &gathered_ : nullptr;
  }

  void sample() {
    World<D>* view = output_world();
    report_.series.t.push_back(sim_.world.t);
    if (!view) {
      for (auto& v : report_.series.values) v.push_back(NAN);
      return;
    }
    auto& w = *view;
    csv_ << std::setprecision(17) << w.t;
    for (std::size_t k = 0; k < probes_.size(); ++k) {
      const double v = probes_[k]->sample(w);
      report_.series.values[k].push_back(v);
      csv_ << "," << std::setprecision(10) << v;
    }
    csv_ << "\n";
    flush_csv();
  }

  void flush_csv() {
    csv_.flush();
    if (!csv_) throw WriteError("cannot write " + csv_path() + ": " + os_error());
  }

  void frame() {
    const World<D>* view = output_world();
    const int f = report_.frames++;
    frame_times_.push_back(sim_.world.t);
    if (!view) return;
    const auto& w = *view;
    if (pvd_) {
      for (std::size_t l = 0; l < w.layers.size(); ++l) {
        write_vtp<D>((std::filesystem::path(opt_.out_dir) / vtp_name(l, f)).string(), w.layers[l],
                     opt_.run_id);
        pvd_->add(w.t, static_cast<int>(l), vtp_name(l, f));
      }
      pvd_->write();
    }
    if (h5_) h5_->write_frame<D>(w, f);
  }

  void checkpoint() {
    namespace fs = std::filesystem;
    const World<D>* view = output_world();
    const fs::path dir = fs::path(opt_.out_dir) / "checkpoints";
    char name[64];
    std::snprintf(name, sizeof name, "_step%010zu.h5", sim_.world.step);
    if (!view) {
      report_.last_checkpoint = (dir / (opt_.case_name + name)).string();  // the first rank's
      return;
    }
    const auto& w = *view;
    StateMap state;
    for (const auto& c : sim_.components) c->save_state(state);
    state["runner.next_probe"] = {next_probe_};
    state["runner.next_frame"] = {next_frame_};
    state["runner.next_checkpoint"] = {next_checkpoint_};
    state["runner.frame_times"] = frame_times_;
    for (std::size_t l = 0; l < w.energy.size(); ++l)
      if (w.energy[l].kept) state["energy." + w.layers[l].name()] = to_numbers(w.energy[l]);
    fs::create_directories(dir);
    const fs::path path = dir / (opt_.case_name + name);
    write_checkpoint<D>(path.string(), w, state, opt_.case_text, physics_of(opt_.resolved_text),
                        opt_.run_id);
    report_.last_checkpoint = path.string();
    // Keep the newest few.
    std::vector<fs::path> all;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string fn = e.path().filename().string();
      if (fn.rfind(opt_.case_name + "_step", 0) == 0 && e.path().extension() == ".h5")
        all.push_back(e.path());
    }
    std::sort(all.begin(), all.end());
    for (std::size_t k = 0; k + static_cast<std::size_t>(opt_.checkpoints_kept) < all.size(); ++k)
      fs::remove(all[k]);
  }

  void finish() {
    if (h5_) h5_->close();
    csv_.close();
  }

  void progress(std::chrono::steady_clock::time_point start, bool last) {
    if (opt_.quiet) return;
    const auto now = std::chrono::steady_clock::now();
    const bool tty = isatty(fileno(stderr));
    const double since = std::chrono::duration<double>(now - last_progress_).count();
    if (!last && since < (tty ? 0.5 : opt_.progress_seconds)) return;
    last_progress_ = now;
    const auto& w = sim_.world;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double done = w.t - t_start_;
    const double eta = done > 0 ? elapsed * (opt_.end_time - w.t) / done : 0.0;
    std::string counts;
    for (const auto& l : w.layers) counts += " " + l.name() + " " + std::to_string(l.size());
    std::fprintf(stderr, "%sstep %zu  t = %.4g / %.4g s  dt = %.3g s  particles:%s  ETA %.0f s%s",
                 tty ? "\r" : "", w.step, w.t, opt_.end_time, w.dt, counts.c_str(), eta,
                 tty && !last ? "   " : "\n");
    std::fflush(stderr);
  }

  Simulation<D>& sim_;
  const std::vector<std::unique_ptr<Probe<D>>>& probes_;
  RunOptions opt_;
  RunReport report_;
  std::string base_;
  std::optional<PvdCollection> pvd_;
  std::unique_ptr<Hdf5Writer> h5_;
  std::ofstream csv_;
  std::vector<double> frame_times_;
  double next_probe_ = 0.0, next_frame_ = 0.0, next_checkpoint_ = INFINITY;
  double t_start_ = 0.0;
  std::chrono::steady_clock::time_point last_progress_;
  bool root_ = true;
  World<D> gathered_;  // a distributed run's whole world at the last output (first rank)
};

}  // namespace geosph
