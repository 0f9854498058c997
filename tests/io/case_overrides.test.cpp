// Overrides of case fields before validation (io/case_overrides.hpp, the CLI's --set).
// Expected values are the overriding values themselves (the override must reach the
// parsed case unchanged) and the validators' own field names.
#include <catch2/catch.hpp>

#include <string>

#include "slidebeam/io/case_overrides.hpp"

using namespace slidebeam;
using namespace slidebeam::io;

namespace {

std::string overrides_example_text(const char* name) {
  return read_text_file(std::string(SLIDEBEAM_SOURCE_DIR) + "/examples/" + name + ".toml");
}

std::vector<CaseOverride> sets(std::initializer_list<const char*> args) {
  std::vector<CaseOverride> v;
  for (const char* a : args) v.push_back(parse_override(a));
  return v;
}

// A small frame case with one load (an array of tables) and no [output] table.
const char* kFrame = R"(
title = "frame"
[material]
E = 1.0
rho = 1.0
[section]
A = 1.0
I = 1.0
[mesh]
start = [0.0, 0.0]
end = [1.0, 0.0]
elements = 4
[[supports]]
node = "start"
fix = ["u1", "u2", "theta"]
[[loads]]
node = "end"
force = [0.0, 1.0]
[analysis]
type = "dynamic"
dt = 0.01
t_end = 1.0
)";

/// The message of the InputError `f` throws (fails the test if it throws nothing).
template <class F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError");
  return InputError("", "");
}

}  // namespace

TEST_CASE("case overrides (--set): key=value parsing", "[io][overrides]") {
  const CaseOverride o = parse_override("loads.0.f2=2.0");
  CHECK(o.path == "loads.0.f2");
  CHECK(o.value == "2.0");
  CHECK(parse_override("title=a=b").value == "a=b");  // split at the first '='
  CHECK(parse_override("title=").value.empty());
  CHECK(input_error([] { parse_override("sliding.elements"); }).field() == "--set");
  CHECK(input_error([] { parse_override("=3"); }).field() == "--set");
  CHECK(input_error([] { parse_override("sliding..elements=3"); }).field() == "--set");
  CHECK(input_error([] { parse_override("sliding elements=3"); }).field() == "--set");
}

TEST_CASE("case overrides (--set): values are TOML values, bare words are strings", "[io][overrides]") {
  auto value = [](const char* text) { return override_value(CaseOverride{"k", text}); };
  CHECK(value("16").get("v")->value_exact<int64_t>() == 16);
  CHECK(value("5e-4").get("v")->value_exact<double>() == 5e-4);
  CHECK(value("-0.25").get("v")->value_exact<double>() == -0.25);
  CHECK(value("true").get("v")->value_exact<bool>() == true);
  CHECK(value("\"quoted text\"").get("v")->value_exact<std::string>() == "quoted text");
  CHECK(value("ida").get("v")->value_exact<std::string>() == "ida");
  CHECK(value("generalized-alpha").get("v")->value_exact<std::string>() == "generalized-alpha");
  CHECK(value("two words").get("v")->value_exact<std::string>() == "two words");
  const toml::table arr = value("[0.0, 2.5]");
  const toml::array* a = arr.get("v")->as_array();
  REQUIRE(a);
  REQUIRE(a->size() == 2);
  CHECK(a->get(1)->value_exact<double>() == 2.5);
  CHECK(value("{ f2 = 3.0 }").get("v")->is_table());
  // Something meant as an array, a table or a quoted string must be valid TOML.
  for (const char* bad : {"[1, 2", "{ f2 = }", "\"open"}) CHECK_THROWS_AS(value(bad), InputError);
}

TEST_CASE("case overrides (--set): overrides reach the sliding case (reverse spaghetti)", "[io][overrides]") {
  const std::string text = overrides_example_text("reverse-spaghetti");
  const CaseSpec base = parse_case(text, "reverse-spaghetti");
  REQUIRE(base.sliding().options.elements == 8);
  const CaseSpec c = parse_case_with_overrides(
      text, "reverse-spaghetti",
      sets({"sliding.elements=16", "analysis.dt=5e-4", "motion.V0=0.1", "analysis.t_end=0.5", "analysis.integrator=generalized-alpha",
            "analysis.rho_inf=0.9", "title=\"short run\"", "output.every=5"}));
  REQUIRE(c.kind() == CaseModel::Sliding);
  CHECK(c.sliding().options.elements == 16);
  CHECK(c.sliding().run.time.dt == 5e-4);
  CHECK(c.sliding().run.time.t_end == 0.5);
  CHECK(c.sliding().run.time.scheme == TimeScheme::GeneralizedAlpha);
  CHECK(c.sliding().run.time.rho_inf == 0.9);
  CHECK(c.sliding().run.time.record_every == 5);
  CHECK(c.title == "short run");
  // quadratic motion with A0 = 0: V(t) = V0 (4.1.32)
  CHECK(c.sliding().motion.motion.at(0.3).V == Approx(0.1).epsilon(1e-15));
  CHECK(c.sliding().motion.motion.at(0.0).L == Approx(0.4255).epsilon(1e-15));
  // Later overrides win.
  CHECK(parse_case_with_overrides(text, "rs", sets({"sliding.elements=16", "sliding.elements=4"})).sliding().options.elements == 4);
}

TEST_CASE("case overrides (--set): array-of-tables indices, appending, created tables", "[io][overrides]") {
  const CaseSpec c = parse_case_with_overrides(kFrame, "frame", sets({"loads.0.force=[0.0, 2.0]", "loads.1.node=2", "loads.1.moment=0.5",
                                                                       "mass.rotary_inertia=true", "output.every=10"}));
  REQUIRE(c.frame().loads.size() == 2);
  CHECK(c.frame().loads[0].fy == 2.0);
  CHECK(c.frame().loads[1].node == 2);
  CHECK(c.frame().loads[1].moment == 0.5);
  CHECK(c.frame().dyn.rotary_inertia);
  CHECK(c.frame().record_every == 10);  // [output] did not exist: created
  // A whole entry as an inline table, and an element of a plain array.
  const CaseSpec d = parse_case_with_overrides(kFrame, "frame", sets({"loads.0={ node = 1, moment = 3.0 }", "mesh.end.0=2.0"}));
  CHECK(d.frame().loads[0].node == 1);
  CHECK(d.frame().loads[0].moment == 3.0);
  CHECK(d.frame().end.x() == 2.0);
}

TEST_CASE("case overrides (--set): errors name the --set", "[io][overrides]") {
  const std::string text = overrides_example_text("reverse-spaghetti");
  auto err = [&](const char* arg) { return input_error([&] { parse_case_with_overrides(text, "rs", sets({arg})); }); };
  {  // a misspelt key: created, then rejected by validation with a suggestion
    const InputError e = err("sliding.elemnts=16");
    CHECK(e.field() == "sliding.elemnts");
    CHECK_THAT(e.what(), Catch::Contains("did you mean 'elements'") && Catch::Contains("--set sliding.elemnts=16"));
  }
  {  // an unknown table
    const InputError e = err("solver.kind=1");
    CHECK_THAT(e.what(), Catch::Contains("--set solver.kind=1"));
  }
  {  // a wrong type and a bad value of an existing key
    CHECK_THAT(err("sliding.elements=abc").what(), Catch::Contains("must be an integer") && Catch::Contains("--set sliding.elements=abc"));
    const InputError e = err("analysis.t_end=-1");
    CHECK(e.field() == "analysis.t_end");
    CHECK_THAT(e.what(), Catch::Contains("--set analysis.t_end=-1"));
  }
  {  // paths that cannot be followed
    CHECK(err("analysis.dt.x=1").field() == "--set analysis.dt.x=1");
    CHECK_THAT(err("analysis.dt.x=1").what(), Catch::Contains("analysis.dt is the number 0.001, not a table"));
    const InputError e = input_error([&] { parse_case_with_overrides(kFrame, "frame", sets({"loads.3.moment=1"})); });
    CHECK(e.field() == "--set loads.3.moment=1");
    CHECK_THAT(e.what(), Catch::Contains("loads has 1 entries"));
    CHECK(input_error([&] { parse_case_with_overrides(kFrame, "frame", sets({"loads.moment=1"})); }).field() == "--set loads.moment=1");
  }
  {  // an array-of-tables entry is named as the validators name it
    const InputError e = input_error([&] { parse_case_with_overrides(kFrame, "frame", sets({"loads.0.forse=[1.0, 0.0]"})); });
    CHECK(e.field() == "loads[0].forse");
    CHECK_THAT(e.what(), Catch::Contains("--set loads.0.forse=[1.0, 0.0]"));
  }
  // Without overrides: exactly parse_case.
  CHECK(parse_case_with_overrides(text, "rs", {}).sliding().options.elements == 8);
}
