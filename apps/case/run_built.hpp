// Runs a built case to its end and writes its outputs and summary.json: the one run that
// run_case and the strength-reduction driver each make.
#pragma once

#include "apps/case/case_builder.hpp"
#include "apps/case/run_case.hpp"

namespace geosph {

template <int D>
CaseOutcome run_built_case(Case<D>& cs, const CaseRequest& request);

}  // namespace geosph
