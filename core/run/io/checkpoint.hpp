// Checkpoints: the whole state a step needs (every field of every layer, the clock, and the
// state components and the runner keep), so a restart continues bit for bit.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/world.hpp"

namespace geosph {

template <int D>
void write_checkpoint(const std::string& path, const World<D>& w, const StateMap& state,
                      const std::string& case_text);

// Replaces the layers' contents (sizes, every field) and the clock by the checkpoint's.
// Layers are matched by name; a layer missing on either side is an error naming it.
template <int D>
void read_checkpoint(const std::string& path, World<D>& w, StateMap& state);

}  // namespace geosph
