// Misspelt keys and values in sliding-beam case files (issue #9): for EVERY key of every
// table of a [sliding] or [galerkin] case (each motion law, each damping, initial-state and
// solver variant), the key with its last letter doubled -- one edit away -- is rejected as
// an unknown key naming the dotted field, with "did you mean '<key>'" for the right key;
// every choice value so misspelt is rejected with "did you mean '<value>'". The expected
// suggestion is the original key itself (edit distance 1, io/suggest.hpp), so no number
// here comes from our own output.
#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "slidebeam/io/case_file.hpp"

using namespace slidebeam;
using namespace slidebeam::io;

namespace {

// The Yuh & Young aluminium strip (chapters 4 and 6) with every key of every table.
const char* kSlidingCC = R"(
title = "typo test"
description = "every key"
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
total_length = 1.0
[channel]
exit = [0.1, -0.2]
angle = 30.0
[motion]
kind = "quadratic"
L0 = 0.4255
V0 = 0.041
A0 = 0.0
[sliding]
formulation = "cc"
elements = 4
strain = "cgsm"
far_end = "free"
gravity = [0.0, -9.81]
[damping]
kind = "rayleigh"
alpha = 0.1
beta = 1e-5
[[loads]]
f1 = 0.0
f2 = 0.01
moment = 0.0
history = "ramp-constant"
t1 = 0.01
[initial]
tip_deflection = 0.01
velocity = "mesh"
increments = 4
[analysis]
t_start = 0.0
t_end = 0.02
dt = 0.005
integrator = "generalized-alpha"
beta = 0.3
gamma = 0.6
rho_inf = 0.8
newton = "full"
energy_tolerance = 1e-12
absolute_energy_tolerance = 0.0
residual_tolerance = 1e-8
max_iterations = 20
max_cutbacks = 2
[output]
every = 1
)";

// ul membrane strain, Yuh & Young damping, a static tip load, table load history.
const char* kSlidingUL = R"(
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "repositional"
L0 = 0.4255
c0 = 0.1
t0 = 2.0
[sliding]
formulation = "ul"
membrane = "pointwise"
[damping]
kind = "yuh-young"
k1 = 0.4874
k2 = 3.124
[[loads]]
f1 = 0.1
history = "table"
times = [0.0, 0.01]
values = [0.0, 1.0]
[initial]
tip_load = [0.0, 0.01, 0.0]
velocity = "material"
[analysis]
t_end = 0.02
dt = 0.005
newton = "modified"
)";

// The parameters of the other motion laws (a [sliding] case with only [motion] changed).
const char* kSlidingMotionTail = R"(
[sliding]
formulation = "stretched"
elements = 2
[analysis]
t_start = 0.5
t_end = 0.52
dt = 0.01
)";
const char* kSlidingBeam = R"(
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
)";
const char* kMotions[] = {
    "[motion]\nkind = \"perturbed\"\nL0 = 0.5\neps = 0.1\nomega_hat = 3.0\nV0 = 0.01\n",
    "[motion]\nkind = \"perturbed\"\nL0 = 0.5\neps = 0.1\nomega_hat_over_omega1 = 11.0\n",
    "[motion]\nkind = \"parabolic\"\nalpha = 0.5\n",
    "[motion]\nkind = \"periodic\"\nL0 = 0.5\na = 0.1\nomega = 2.0\n",
    "[motion]\nkind = \"periodic\"\nL0 = 0.5\na = 0.1\nomega_ratio = 0.8\n",
    "[motion]\nkind = \"constant\"\nL0 = 0.5\n",
};

const char* kGalerkinRK = R"(
title = "typo test"
description = "every key"
[beam]
E = 68.96e9
I = 1.059e-11
rho = 3144.3858
A = 4.3434e-5
length = 1.0
[motion]
kind = "quadratic"
L0 = 0.525
V0 = -0.1145
[galerkin]
support = "cantilever"
modes = 3
model = "nonlinear"
gravity = 9.81
damping = "constant"
zeta = [0.01, 0.02]
[initial]
q0 = [0.01, 0.0, 0.0]
qdot0 = [0.0, 0.0, 0.0]
[analysis]
t_start = 0.0
t_end = 1.0
solver = "rk45"
dt = 0.01
rtol = 1e-8
atol = 1e-10
output_dt = 0.01
min_length = 0.01
)";

const char* kGalerkinAlpha = R"(
[beam]
E = 68.96e9
I = 1.059e-11
rho = 3144.3858
A = 4.3434e-5
[motion]
kind = "repositional"
L0 = 0.4255
c0 = 0.1
t0 = 2.0
[galerkin]
support = "clamped-clamped"
damping = "yuh-young"
[initial]
tip_deflection = 0.01
shape = "mode1"
[analysis]
t_end = 1.0
solver = "generalized-alpha"
dt = 0.001
rho_inf = 0.8
)";

// One step into the tree: a key, and an index for an array of tables.
struct Step {
  std::string key;
  int index = -1;
};
using Location = std::vector<Step>;

std::string dotted(const Location& loc, const std::string& key) {
  std::string s;
  for (const Step& st : loc) s += st.key + (st.index >= 0 ? "[" + std::to_string(st.index) + "]" : "") + ".";
  return s + key;
}

toml::table& resolve(toml::table& root, const Location& loc) {
  toml::table* t = &root;
  for (const Step& st : loc) {
    toml::node* n = t->get(st.key);
    if (st.index >= 0) n = n->as_array()->get(static_cast<std::size_t>(st.index));
    t = n->as_table();
  }
  return *t;
}

// Every key of the tree (table names included), with the table that holds it.
void collect(const toml::table& t, const Location& loc, std::vector<std::pair<Location, std::string>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    out.emplace_back(loc, key);
    if (const toml::table* sub = v.as_table()) {
      Location l = loc;
      l.push_back({key});
      collect(*sub, l, out);
    } else if (v.is_array_of_tables()) {
      const toml::array& a = *v.as_array();
      for (std::size_t i = 0; i < a.size(); ++i) {
        Location l = loc;
        l.push_back({key, static_cast<int>(i)});
        collect(*a.get(i)->as_table(), l, out);
      }
    }
  }
}

std::pair<std::string, std::string> tree_error_of(const toml::table& root) {
  try {
    (void)parse_case(root, "case");
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"", ""};
}

std::string doubled(const std::string& s) { return s + s.back(); }  // one insertion: edit distance 1

// Misspells every key of `text` in turn (and every string value other than title and
// description) and checks the error names it with the right suggestion.
void check_every_key(const std::string& text) {
  const toml::table base = toml::parse(text);
  CHECK(tree_error_of(base).second.empty());  // the unchanged case is valid
  std::vector<std::pair<Location, std::string>> keys;
  collect(base, {}, keys);
  REQUIRE(keys.size() > 5);
  for (const auto& [loc, key] : keys) {
    {
      toml::table root = base;
      toml::table& t = resolve(root, loc);
      t.insert(doubled(key), *t.get(key));  // a copy of the value under the misspelt key
      t.erase(key);
      const auto [field, what] = tree_error_of(root);
      INFO("key " << dotted(loc, key) << ": " << what);
      CHECK(field == dotted(loc, doubled(key)));
      CHECK(what.find("unknown key (did you mean '" + key + "'?)") != std::string::npos);
    }
    toml::table copy = base;
    const auto s = resolve(copy, loc).get(key)->value_exact<std::string>();
    if (!s || s->empty() || (loc.empty() && (key == "title" || key == "description"))) continue;
    toml::table root = base;
    resolve(root, loc).insert_or_assign(key, doubled(*s));
    const auto [field, what] = tree_error_of(root);
    INFO("value " << dotted(loc, key) << " = \"" << doubled(*s) << "\": " << what);
    CHECK(field == dotted(loc, key));
    CHECK(what.find("'" + doubled(*s) + "' is not allowed (did you mean '" + *s + "'?)") != std::string::npos);
  }
}

}  // namespace

TEST_CASE("sliding case: every key and choice misspelt gets a did-you-mean", "[sliding][io][reliability]") {
  SECTION("cc, channel, rayleigh, tip deflection, generalized-alpha") { check_every_key(kSlidingCC); }
  SECTION("ul membrane, yuh-young, tip load, table history") { check_every_key(kSlidingUL); }
  SECTION("the parameters of every other motion law") {
    for (const char* m : kMotions) {
      INFO(m);
      check_every_key(std::string(kSlidingBeam) + m + kSlidingMotionTail);
    }
  }
}

TEST_CASE("galerkin case: every key and choice misspelt gets a did-you-mean", "[galerkin][io][reliability]") {
  SECTION("rk45, nonlinear, constant damping, modal initial state") { check_every_key(kGalerkinRK); }
  SECTION("generalized-alpha, clamped-clamped, yuh-young, tip deflection") { check_every_key(kGalerkinAlpha); }
}

TEST_CASE("sliding case: integrator = \"ida\" keys misspelt get a did-you-mean", "[sliding][io][reliability]") {
  // rtol, atol, max_order exist only with integrator = "ida"; the key check of [analysis]
  // runs before the integrator is looked at, so this holds with and without SUNDIALS.
  for (const char* key : {"rtol", "atol", "max_order"}) {
    const std::string text = std::string(kSlidingBeam) + "[motion]\nkind = \"constant\"\nL0 = 0.5\n[sliding]\n[analysis]\nt_end = 0.1\n"
                                                         "dt = 0.01\nintegrator = \"ida\"\n" + doubled(key) + " = 1\n";
    const auto [field, what] = tree_error_of(toml::parse(text));
    INFO(what);
    CHECK(field == "analysis." + doubled(key));
    CHECK(what.find(std::string("unknown key (did you mean '") + key + "'?)") != std::string::npos);
  }
}
