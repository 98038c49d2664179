// SPDX-License-Identifier: MIT
// Must NOT compile: a steady law without a validate_law overload, handed to SpringBlock. The test "slider: a law
// without validate_law ..." (tests/slider/CMakeLists.txt) builds this file and expects spring_block.hpp's
// static_assert message, rather than an overload-resolution error deep in the header.
#include <string_view>

#include "gouge/friction/steady.hpp"
#include "gouge/slider/spring_block.hpp"

namespace mylab {
struct Unchecked {
  static constexpr std::string_view name = "unchecked";
  [[nodiscard]] double mu_ss(double) const { return 0.3; }
  [[nodiscard]] double dmu_ss_dI(double) const { return 0.0; }
};
static_assert(gouge::friction::SteadyLaw<Unchecked>);
}  // namespace mylab

void validate_unchecked() {
  const gouge::slider::SpringBlock<mylab::Unchecked> block{};
  block.validate();
}
