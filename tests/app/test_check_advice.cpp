// SPDX-License-Identifier: MIT
// `hemosph check`'s advice on the step: it offers only what the case can take. A free rigid body
// needs the explicit central viscosity (the implicit solve takes the Morris form, which free bodies
// refuse), so the free disc's check must not suggest implicit viscosity, and under the
// incompressible scheme nothing at all would lift its viscous limit but the spacing; a creeping
// flow without free bodies is told what isph with implicit viscosity would step.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "app/case/reader.hpp"
#include "app/check.hpp"
#include "app/scene.hpp"

using namespace hemosph::app;

namespace {

template <int D>
std::string check_text(const std::string& file) {
  const CaseReader r(HEMOSPH_SOURCE_DIR "/" + file);
  auto scene = build_scene<D>(r);
  std::ostringstream out;
  check_scene(r, *scene, out, {});
  return out.str();
}

}  // namespace

TEST(CheckAdvice, AFreeBodyIsNotOfferedTheImplicitViscosity) {
  // Weakly compressible: its acoustic step equals the viscous one, and isph with the explicit
  // viscosity would take the same, so no creeping-flow advice.
  const std::string explicit_run = check_text<2>("cases/validation/jeffery_disc_couette_2d.yaml");
  EXPECT_EQ(explicit_run.find("implicit_viscosity: true"), std::string::npos) << explicit_run;
  EXPECT_EQ(explicit_run.find("creeping flow"), std::string::npos) << explicit_run;
  const std::string isph = check_text<2>("cases/validation/jeffery_disc_couette_2d_isph.yaml");
  EXPECT_NE(isph.find("implicit viscosity does not take free bodies"), std::string::npos) << isph;
  EXPECT_EQ(isph.find("implicit viscosity or a larger spacing"), std::string::npos) << isph;
}

TEST(CheckAdvice, ACreepingFlowWithoutFreeBodiesIsToldWhatIsphWouldStep) {
  const std::string text = check_text<2>("cases/validation/stenosis_lubrication_75_2d.yaml");
  EXPECT_NE(text.find("isph with methods.implicit_viscosity: true would step"), std::string::npos) << text;
}
