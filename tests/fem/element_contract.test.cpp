// The element contracts of fem/element_contract.hpp: every kernel of elements/ satisfies
// its contract and the optional hooks it is known to offer are detected; kernels that
// break a contract are told apart (the traits can fail).
#include <catch2/catch.hpp>

#include "slidebeam/slidebeam.hpp"

using namespace slidebeam;

namespace {
struct NoEvaluate {
  static constexpr int num_dofs = 2;
};
struct WrongSize {  // a sliding kernel must have 6 DOFs
  static constexpr int num_dofs = 4;
};
}  // namespace

TEST_CASE("element contracts: every kernel satisfies its contract", "[fem][contract]") {
  STATIC_REQUIRE(is_fixed_length_element_v<CorotationalBeam2D>);
  STATIC_REQUIRE(is_fixed_length_element_v<UpdatedLagrangianBeam2D>);
  STATIC_REQUIRE(is_fixed_length_element_v<UpdatedLagrangianBeam3D>);
  STATIC_REQUIRE(is_fixed_length_element_v<Truss2D>);
  STATIC_REQUIRE(is_fixed_length_element_v<PointMass2D>);
  STATIC_REQUIRE(is_fixed_length_element_v<GroundSpring>);
  STATIC_REQUIRE(is_sliding_element_v<SlidingCorotationalBeam2D>);
  STATIC_REQUIRE(is_sliding_element_v<SlidingULBeam2D>);
  STATIC_REQUIRE(is_sliding_element_v<SlidingStretchedBeam2D>);
  STATIC_REQUIRE(is_sliding_element_v<SlidingLinearBeam2D>);
}

TEST_CASE("element contracts: optional hooks are detected where they exist", "[fem][contract]") {
  STATIC_REQUIRE(detail::has_local_state_pass<CorotationalBeam2D>::value);
  STATIC_REQUIRE(detail::has_evaluate_combined<CorotationalBeam2D>::value);
  STATIC_REQUIRE_FALSE(detail::has_local_state_pass<Truss2D>::value);
  STATIC_REQUIRE(detail::has_sliding_energies<SlidingCorotationalBeam2D>::value);
  STATIC_REQUIRE(detail::has_rate_offset<SlidingCorotationalBeam2D>::value);
  STATIC_REQUIRE_FALSE(detail::has_rate_offset<SlidingLinearBeam2D>::value);
}

TEST_CASE("element contracts: kernels that break a contract are rejected", "[fem][contract]") {
  STATIC_REQUIRE_FALSE(is_fixed_length_element_v<NoEvaluate>);
  STATIC_REQUIRE_FALSE(is_fixed_length_element_v<int>);
  STATIC_REQUIRE_FALSE(is_sliding_element_v<WrongSize>);
  STATIC_REQUIRE_FALSE(is_sliding_element_v<CorotationalBeam2D>);         // fixed-length, not sliding
  STATIC_REQUIRE_FALSE(is_fixed_length_element_v<SlidingCorotationalBeam2D>);  // and the other way round
}
