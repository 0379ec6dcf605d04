// Runs a simulation to its end time: probes to probes.csv, frames to .vtp/.pvd and .h5, a
// progress line, and a last frame for inspection when the run blows up.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/hdf5_writer.hpp"
#include "core/io/vtk_writer.hpp"
#include "core/probes/probe.hpp"
#include "core/results.hpp"
#include "core/simulation.hpp"

namespace geosph {

struct RunOptions {
  std::string out_dir;
  std::string case_name;
  std::string case_text;      // the case as given (after --set)
  std::string resolved_text;  // every key with the value used, defaults included
  double end_time = 1.0;
  double frame_interval = 0.1;
  double probe_interval = 0.01;
  bool vtk = true;
  bool hdf5 = true;
  bool quiet = false;
  double progress_seconds = 10.0;  // a plain line this often when not on a terminal
};

struct RunReport {
  std::size_t steps = 0;
  double wall_seconds = 0.0;
  std::size_t particles = 0;
  double particle_steps = 0.0;  // sum over steps of the moving particles
  ProbeSeries series;
  int frames = 0;
};

template <int D>
class Runner {
 public:
  Runner(Simulation<D>& sim, const std::vector<std::unique_ptr<Probe<D>>>& probes, RunOptions opt)
      : sim_(sim), probes_(probes), opt_(std::move(opt)) {}

  RunReport run() {
    namespace fs = std::filesystem;
    fs::create_directories(opt_.out_dir);
    const std::string base = (fs::path(opt_.out_dir) / opt_.case_name).string();
    if (opt_.vtk) pvd_.emplace(base + ".pvd");
    if (opt_.hdf5) h5_ = std::make_unique<Hdf5Writer>(base + ".h5", opt_.case_text, opt_.resolved_text, D);
    csv_.open((fs::path(opt_.out_dir) / "probes.csv").string(), std::ios::trunc);
    csv_ << "t";
    for (const auto& p : probes_) {
      csv_ << "," << p->name();
      report_.series.names.push_back(p->name());
    }
    csv_ << "\n";
    report_.series.values.resize(probes_.size());

    const auto start = std::chrono::steady_clock::now();
    auto& w = sim_.world;
    report_.particles = w.particle_count();
    std::size_t moving = 0;
    for (std::size_t l = 0; l < w.layers.size(); ++l)
      if (w.integrated[l]) moving += w.layers[l].size();
    sim_.initialize();
    sample();
    frame();
    double next_probe = opt_.probe_interval, next_frame = opt_.frame_interval;
    last_progress_ = start;
    try {
      while (w.t < opt_.end_time - 1e-12) {
        sim_.step();
        ++report_.steps;
        report_.particle_steps += static_cast<double>(moving);
        if (w.t >= next_probe - 1e-12) {
          sample();
          while (next_probe <= w.t + 1e-12) next_probe += opt_.probe_interval;
        }
        if (w.t >= next_frame - 1e-12) {
          frame();
          while (next_frame <= w.t + 1e-12) next_frame += opt_.frame_interval;
        }
        progress(start, false);
      }
    } catch (...) {
      // Keep what the run reached for inspection, then report the failure.
      try {
        frame();
        finish();
      } catch (...) {
      }
      if (!opt_.quiet) std::fprintf(stderr, "\n");
      throw;
    }
    if (report_.series.t.empty() || report_.series.t.back() < w.t) sample();
    progress(start, true);
    finish();
    report_.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report_;
  }

 private:
  void sample() {
    auto& w = sim_.world;
    report_.series.t.push_back(w.t);
    csv_ << std::setprecision(10) << w.t;
    for (std::size_t k = 0; k < probes_.size(); ++k) {
      const double v = probes_[k]->sample(w);
      report_.series.values[k].push_back(v);
      csv_ << "," << v;
    }
    csv_ << "\n";
    csv_.flush();
  }

  void frame() {
    auto& w = sim_.world;
    const int f = report_.frames++;
    if (pvd_) {
      for (std::size_t l = 0; l < w.layers.size(); ++l) {
        std::ostringstream name;
        name << opt_.case_name << "_" << w.layers[l].name() << "_" << std::setw(5) << std::setfill('0') << f << ".vtp";
        write_vtp<D>((std::filesystem::path(opt_.out_dir) / name.str()).string(), w.layers[l]);
        pvd_->add(w.t, static_cast<int>(l), name.str());
      }
      pvd_->write();
    }
    if (h5_) h5_->write_frame<D>(w, f);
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
    const double eta = w.t > 0 ? elapsed * (opt_.end_time - w.t) / w.t : 0.0;
    std::fprintf(stderr, "%sstep %zu  t = %.4g / %.4g s  dt = %.3g s  particles = %zu  ETA %.0f s%s",
                 tty ? "\r" : "", w.step, w.t, opt_.end_time, w.dt, w.particle_count(), eta,
                 tty && !last ? "   " : "\n");
    std::fflush(stderr);
  }

  Simulation<D>& sim_;
  const std::vector<std::unique_ptr<Probe<D>>>& probes_;
  RunOptions opt_;
  RunReport report_;
  std::optional<PvdCollection> pvd_;
  std::unique_ptr<Hdf5Writer> h5_;
  std::ofstream csv_;
  std::chrono::steady_clock::time_point last_progress_;
};

}  // namespace geosph
