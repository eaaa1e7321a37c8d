/// \file dtmb4119_mesh.hpp
/// \brief The DTMB 4119 panel mesh of dtmb4119_panels.hpp for GoogleTest tests: a failed build
/// (the wake re-panelling's status) is a test failure naming the reason.
#pragma once

#include <gtest/gtest.h>

#include "tests/support/dtmb4119_panels.hpp"

namespace hf::test {

/// NC x MR panels with a hub or a root cap, `revolutions` wake turns, `blades` blades.
inline PanelMesh Dtmb4119Mesh(int nc, int mr, bool hub, double revolutions = 3.0, int blades = 3) {
  PanelMesh mesh;
  const Status st = Dtmb4119Panels(nc, mr, hub, &mesh, revolutions, blades);
  EXPECT_TRUE(st.ok()) << st.message;
  return mesh;
}

}  // namespace hf::test
