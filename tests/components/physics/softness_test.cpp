// Contact softness as a spring and damper per contact (docs/scenes.md, "Contact softness"):
// ODE's soft_erp/soft_cfm at step h against k and c, the material forms, how restitution
// depends on mass in each, and the parser's errors.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "components/physics/contact_model.h"
#include "components/physics/ode_world.h"
#include "tests/support/drop_support.h"

namespace tactus {
namespace {

using physics::erp_cfm;
using physics::ErpCfm;
using physics::spring_damper;
using test::drop_ball;
constexpr double kH = 0.005, kG = 9.81;

TEST(Softness, ErpCfmAndSpringDamperRoundTrip) {
  // The default material at 5 ms: k = 0.2 / (0.005 × 1e-5) = 4e6 N/m, c = 0.8 / 1e-5.
  const auto s = spring_damper({0.2, 1e-5}, kH);
  EXPECT_NEAR(s.k_N_m, 4e6, 1e-6);
  EXPECT_NEAR(s.c_N_s_m, 8e4, 1e-8);
  for (const ErpCfm e : {ErpCfm{0.2, 1e-5}, ErpCfm{0.8, 1e-9}, ErpCfm{0.01, 0.3}}) {
    const ErpCfm back = erp_cfm(spring_damper(e, kH), kH);
    EXPECT_NEAR(back.erp, e.erp, 1e-14 * e.erp);
    EXPECT_NEAR(back.cfm, e.cfm, 1e-14 * e.cfm);
  }
  const auto k = physics::spring_from_frequency(10, 0.5, 2);  // w = 20 pi
  EXPECT_NEAR(k.k_N_m, 2 * 400 * M_PI * M_PI, 1e-9);
  EXPECT_NEAR(k.c_N_s_m, 2 * 0.5 * 2 * 20 * M_PI, 1e-12);
}

// The steady depth of a ball resting on the ground, after 2 s.
double resting_depth_m(double mass_kg, const std::string& material) {
  const physics::Scene scene = physics::parse_scene(
      // ODE's bounce: under `apex` with restitution a ball sinking into a soft spring faster than
      // bounce_threshold_m_s would count as an impact and stop at the surface (docs/scenes.md).
      "materials:\n  - {name: m, bounce_model: ode, " + material +
          "}\nstatic:\n  - {name: ground, shape: plane, normal: [0, 0, 1], material: m}\n"
          "bodies:\n  - {name: ball, shape: sphere, radius_m: 0.05, mass_kg: " +
          std::to_string(mass_kg) + ", material: m, p_m: [0, 0, 0.05]}\n",
      "rest.yaml", {});
  physics::WorldParams params;
  params.sleep_steps = 0;
  physics::OdeWorld world(scene, params);
  for (int k = 0; k < 400; ++k) world.step(kH, 0);
  return 0.05 - world.state(0).p_m[2];
}

TEST(Softness, AStiffnessSinksTheRestingBallByMgOverK) {
  // ODE's row is an implicit spring: at rest its force k × depth carries m g. 1e-9 m: the
  // damping has settled the 2 s run to rounding.
  for (double m : {0.3, 3.0}) {
    EXPECT_NEAR(resting_depth_m(m, "stiffness_N_m: 1e4, damping_N_s_m: 50"), m * kG / 1e4, 1e-9);
    // The same spring given as ODE's parameters at 5 ms sinks the same.
    const ErpCfm e = erp_cfm({1e4, 50}, kH);
    EXPECT_NEAR(resting_depth_m(m, "soft_erp: " + std::to_string(e.erp) +
                                       ", soft_cfm: " + std::to_string(e.cfm)),
                m * kG / 1e4, 1e-6 * m * kG / 1e4 + 1e-9);
    // A frequency form: k = m w², so the depth g / w² does not depend on the mass.
    const double w = 2 * M_PI * 20;
    EXPECT_NEAR(resting_depth_m(m, "contact_frequency_Hz: 20, contact_damping_ratio: 1"),
                kG / (w * w), 1e-9);
  }
}

// ODE's bounce sets the row's target to e u (u the approach speed before the step); the
// row's CFM then gives way by cfm × its force: with beta = m cfm / h,
// e_eff = (e - beta (1 + g h / u)) / (1 + beta).
double predicted_restitution(double e, double m, double cfm, double u) {
  const double beta = m * cfm / kH;
  return (e - beta * (1 + kG * kH / u)) / (1 + beta);
}

TEST(Softness, RestitutionDependsOnMassThroughTheCfmAndNotWithAFrequency) {
  const double e = 0.8, drop = 1.0;
  const std::string ode = "restitution: 0.8, bounce_threshold_m_s: 0.01, bounce_model: ode, ";
  for (const std::string form :
       {"soft_erp: 0.2, soft_cfm: 1e-5", "stiffness_N_m: 2e5, damping_N_s_m: 2000",
        "contact_frequency_Hz: 200, contact_damping_ratio: 1"}) {
    const auto light = drop_ball(drop, 0.3, ode + form), heavy = drop_ball(drop, 3.0, ode + form);
    std::printf("  %s: e 0.3 kg %.4f (apex %.4f m), 3 kg %.4f (apex %.4f m)\n", form.c_str(),
                light.restitution, light.apex_m, heavy.restitution, heavy.apex_m);
    if (form[0] == 'c') {  // k and c grow with the mass: the same restitution, to rounding
      EXPECT_NEAR(light.restitution, heavy.restitution, 1e-9);
      continue;
    }
    const double cfm = form[1] == 'o' ? 1e-5 : erp_cfm({2e5, 2000}, kH).cfm;
    for (const auto& [d, m] : {std::pair{light, 0.3}, std::pair{heavy, 3.0}})
      EXPECT_NEAR(d.restitution, predicted_restitution(e, m, cfm, d.v_in_m_s), 1e-6) << form;
    EXPECT_LT(heavy.restitution, light.restitution - 0.005) << form;
  }
  // The default bounce_model apex: its impact row is rigid, no mass dependence in any form.
  for (const std::string form :
       {"soft_erp: 0.2, soft_cfm: 1e-5", "stiffness_N_m: 2e5, damping_N_s_m: 2000"}) {
    const std::string apex = "restitution: 0.8, bounce_threshold_m_s: 0.01, " + form;
    EXPECT_NEAR(drop_ball(drop, 0.3, apex).apex_m, drop_ball(drop, 3.0, apex).apex_m, 1e-6);
  }
}

struct BadMaterial {
  const char* entry;
  const char* message;  // after "soft.yaml:"
};

TEST(Softness, ParserRefusesMixedOrIncompleteForms) {
  const BadMaterial cases[] = {
      {"{name: r, soft_erp: 0.3, stiffness_N_m: 1e4, damping_N_s_m: 10}",
       "2:45: material 'r': stiffness_N_m/damping_N_s_m and soft_erp/soft_cfm both give the "
       "contact's softness; give one form"},
      {"{name: r, stiffness_N_m: 1e4}",
       "2:30: material 'r': give both stiffness_N_m and damping_N_s_m (damping_N_s_m: N s/m, 0 for "
       "none)"},
      {"{name: r, stiffness_N_m: 1e4, damping_N_s_m: 1, contact_frequency_Hz: 5, "
       "contact_damping_ratio: 1}",
       "2:75: material 'r': contact_frequency_Hz/contact_damping_ratio and "
       "stiffness_N_m/damping_N_s_m both give the contact's softness; give one form"},
      {"{name: r, stiffness_N_m: 0, damping_N_s_m: 1}",
       "2:30: material 'r': stiffness_N_m must be positive and at most 1e+12, got 0"},
      {"{name: r, contact_frequency_Hz: 30, contact_damping_ratio: -1}",
       "2:64: material 'r': contact_damping_ratio must be in [0, 1e+06], got -1"},
      {"{name: r, bounce_model: exact}",
       "2:29: material 'r': bounce_model must be ode or apex, got 'exact'"},
  };
  for (const auto& c : cases) {
    try {
      physics::parse_scene(std::string("materials:\n  - ") + c.entry + "\n", "soft.yaml", {});
      ADD_FAILURE() << c.entry;
    } catch (const SpecError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("soft.yaml:") + c.message) << c.entry;
    }
  }
  // A pair may switch the form back: the pair's own keys decide.
  const physics::Scene s = physics::parse_scene(
      "materials:\n  - {name: r, stiffness_N_m: 1e4, damping_N_s_m: 10}\n"
      "  - {name: q, stiffness_N_m: 3e4, damping_N_s_m: 30}\n"
      "pairs:\n  - {materials: [r, default], soft_erp: 0.5, soft_cfm: 1e-6}\n",
      "soft.yaml", {});
  EXPECT_EQ(s.combine(1, 0).softness, physics::Material::kErpCfm);
  EXPECT_EQ(s.combine(0, 0).softness, physics::Material::kErpCfm);
  const physics::Material mean = s.combine(1, 2);  // the means, like soft_erp/soft_cfm
  EXPECT_EQ(mean.softness, physics::Material::kSpring);
  EXPECT_DOUBLE_EQ(mean.stiffness_N_m, 2e4);
  EXPECT_DOUBLE_EQ(mean.damping_N_s_m, 20);
  EXPECT_EQ(s.combine(2, 0).softness, physics::Material::kSpring);  // physical over ODE's
}

}  // namespace
}  // namespace tactus
