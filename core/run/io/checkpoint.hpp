// Checkpoints: the whole state a step needs (every field of every layer, the clock, and the
// state components and the runner keep), so a restart continues bit for bit.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/world.hpp"

namespace geosph {

// The lines of a resolved case ("key: value") that decide what a run computes: all but the end
// time, the outputs, the probes and comments, so that a restart may run longer or sample more.
std::string physics_of(const std::string& resolved_text);

// Format 2: data checksummed (Fletcher-32), the case's physics kept to compare on restart.
// `physics` is physics_of(the resolved case); `run_id` names the run that wrote it.
template <int D>
void write_checkpoint(const std::string& path, const World<D>& w, const StateMap& state,
                      const std::string& case_text, const std::string& physics = {},
                      const std::string& run_id = {});

// Replaces the layers' contents (sizes, every field) and the clock by the checkpoint's, after
// checking them: the format, the clock, every array's length and checksum, and, where `physics`
// is given, the case's physics against the checkpoint's. Layers are matched by name; a layer
// missing on either side is an error naming it. A changed case is an error naming the keys that
// differ, unless `force`: then they are returned, for the summary to say.
template <int D>
std::string read_checkpoint(const std::string& path, World<D>& w, StateMap& state,
                            const std::string& physics = {}, bool force = false);

}  // namespace geosph
