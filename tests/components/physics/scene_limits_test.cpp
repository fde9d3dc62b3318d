// Scenes that would drive ODE outside what it computes are refused at load, at their place,
// with the documented range (docs/scenes.md, "Physical ranges"); what still reaches an ODE
// internal error is a run-time fault with the trace intact, not an abort.
#include <gtest/gtest.h>

#include "components/kernel/trace.h"
#include "tests/support/physics_support.h"

namespace tactus {
namespace {

using test::write;

struct BadScene {
  const char* scene;
  const char* message;  // from "bad.yaml" on
};

void PrintTo(const BadScene& c, std::ostream* os) {
  *os << c.message;
}

const BadScene kCases[] = {
    {"bodies:\n  - {name: a, shape: sphere, radius_m: 0.1, mass_kg: 1e300}\n",
     "bad.yaml:2:54: body 'a': mass_kg must be between 1e-06 and 1e+06 kg, got 1e+300"},
    {"bodies:\n  - {name: a, shape: sphere, radius_m: 1e200}\n",
     "bad.yaml:2:40: body 'a': radius_m must be between 1e-04 and 1000 m, got 1e+200"},
    {"bodies:\n  - {name: a, shape: box, size_m: [1e-300, 1, 1]}\n",
     "bad.yaml:2:35: body 'a': size_m must be between 1e-04 and 1000 m, got 1e-300"},
    {"bodies:\n  - {name: a, shape: sphere, radius_m: 0.1, density_kg_m3: 1e300}\n",
     "bad.yaml:2:60: body 'a': density_kg_m3 must be between 0.001 and 1e+06 kg/m^3, got 1e+300"},
    {"bodies:\n  - {name: a, shape: box, size_m: [1000, 1000, 1000], density_kg_m3: 1e6}\n",
     "bad.yaml:2:5: body 'a': its mass from density_kg_m3 × volume, 1e+15 kg, must be between "
     "1e-06 and 1e+06 kg; give mass_kg or change the density"},
    {"bodies:\n  - {name: a, shape: sphere, radius_m: 0.1, p_m: [1e300, 0, 0]}\n",
     "bad.yaml:2:50: body 'a': p_m: each component must be within ±10000 m, got 1e+300"},
    {"bodies:\n  - {name: a, shape: sphere, radius_m: 0.1, v_m_s: [0, 1e5, 0]}\n",
     "bad.yaml:2:52: body 'a': v_m_s: each component must be within ±10000 m/s, got 1e+05"},
    {"gravity_m_s2: [0, 0, -1e9]\n",
     "bad.yaml:1:15: gravity_m_s2: each component must be within ±1000 m/s^2, got -1e+09"},
    {"static:\n  - {name: g, shape: plane, normal: [0, 0, 1], offset_m: 1e9}\n",
     "bad.yaml:2:58: body 'g': offset_m must be within ±10000 m"},
    {"bodies:\n  - {name: a, shape: sphere, radius_m: 0.1}\njoints:\n  - {name: j, type: ball, "
     "bodies: [a, a], anchor_m: [0, 0, 0]}\n",
     "bad.yaml:4:35: joint 'j': bodies: 'a' is named twice; a joint joins two different bodies "
     "(or a body and `world`)"},
    {"bodies:\n  - {name: a, shape: sphere, radius_m: 0.1}\njoints:\n  - {name: j, type: fixed, "
     "bodies: [a]}\n  - {name: j, type: fixed, bodies: [a]}\n",
     "bad.yaml:5:12: joint 'j' is declared twice (first at bad.yaml:4:12)"},
    {"materials:\n  - {name: ice, mu: 0.1}\n  - {name: ice, mu: 0.2}\n",
     "bad.yaml:3:5: material 'ice' is declared twice (first at bad.yaml:2:5)"},
    {"materials:\n  - {name: ice, soft_erp: 1.5}\n",
     "bad.yaml:2:27: material 'ice': soft_erp must be in [0, 1], got 1.5"},
    {"materials:\n  - {name: ice, soft_cfm: -1e-5}\n",
     "bad.yaml:2:27: material 'ice': soft_cfm must not be negative, got -1e-05"},
    {"materials:\n  - {name: ice}\npairs:\n  - {materials: [ice, default], soft_erp: -0.1}\n",
     "bad.yaml:4:43: the pair ice/default: soft_erp must be in [0, 1], got -0.1"},
    {"bodies:\n  - {name: a, shape: sphere, radius_m: 0.1, radius_m: 0.2}\n",
     "bad.yaml:2:45: key 'radius_m' is given twice in this map (first at bad.yaml:2:30); keep "
     "one"},
};

std::string scene_error(const std::string& scene) {
  const std::string f = write("bad.yaml", scene);
  try {
    test::make_system(
        "run: {duration: 1 s}\ninstances:\n  - {name: w, impl: physics.ode, "
        "params: {scene: " +
        f + "}}\n");
  } catch (const SpecError& e) {
    std::string m = e.what();
    for (size_t at; (at = m.find(f)) != std::string::npos;) m.replace(at, f.size(), "bad.yaml");
    return m.substr(m.find("bad.yaml"));
  }
  return "no error";
}

class SceneLimits : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneLimits, AreRefusedAtTheirPlace) {
  EXPECT_EQ(scene_error(GetParam().scene), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(, SceneLimits, ::testing::ValuesIn(kCases));

// A mesh that encloses no solid, or winds inward, is refused at its body's entry (it used to
// stop the run when the world was built).
TEST(SceneMeshes, AnOpenOrInvertedMeshIsRefusedAtItsEntry) {
  const std::string flat = write("flat.stl",
                                 "solid f\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                 "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid f\n");
  EXPECT_EQ(scene_error("bodies:\n  - {name: f, shape: mesh, mesh: " + flat + "}\n"),
            "bad.yaml:2:5: body 'f': the volume is zero: the mesh does not enclose a solid");
}

// A kinematic target with a zero quaternion makes ODE's normalisation fail inside the step;
// Debian's ODE has its internal checks on and would abort(). It is a RunError instead, and the
// trace written up to the fault stays readable.
TEST(OdeErrors, AnInternalErrorIsARunTimeFaultWithTheTraceIntact) {
  System sys = test::scene_system(
      "bodies:\n  - {name: a, shape: sphere, radius_m: 0.1, mass_kg: 1, kinematic: true}\n",
      "100 ms", "",
      "timeline:\n  - {at: 10 ms, set: world.a_target, value: [[0, 0, 1], [0, 0, 0, 0], [0, 0, "
      "0], [0, 0, 0]]}\n");
  const std::string trace = test::temp_path("ode_fault.trace");
  try {
    test::run_system(sys, trace);
    ADD_FAILURE() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(),
                 "the physics engine stopped on an internal error (ODE 1: assertion "
                 "\"!bSafeNormalize4Fault\" failed in dxNormalize4() [odemath.h:53]); the scene "
                 "or the step drove it outside what it can compute");
  }
  TraceReader r(trace);
  TraceInstant in;
  int instants = 0;
  while (r.next(in)) ++instants;
  EXPECT_EQ(instants, 2);  // 0 and 5 ms; the step at 10 ms failed
}

}  // namespace
}  // namespace tactus
