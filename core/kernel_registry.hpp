// Kernels by name: each entry makes the kernel for a smoothing length h.
#pragma once

#include "core/kernel.hpp"
#include "core/registry.hpp"

namespace geosph {

template <int D>
using KernelRegistry = Registry<Kernel<D>, double>;

template <int D>
void register_kernels(KernelRegistry<D>& r) {
  r.add(
      "cubic_spline", [](double h) -> Kernel<D> { return CubicSpline<D>(h); }, {},
      "cubic B-spline of the seed paper, support 2h");
  r.add(
      "wendland_c2", [](double h) -> Kernel<D> { return WendlandC2<D>(h); }, {},
      "Wendland C2, support 2h");
}

}  // namespace geosph
