// The neighbour list's skin (numerics.neighbor_skin, Scene::adapt_skin): it
// changes how often the list is built and how many pairs it holds, never the
// run. The same scenes are stepped with the adaptive skin and with fixed ones
// from 0.03 to 0.4 R_p and compared bit for bit; the adaptive skin is seen to
// widen where the shear renews the list often and to narrow where the list
// outlasts its evaluations.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <string>

#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

// The nine plug-ins, with a low barrier (-10 mV) so that contacts form soon.
const std::string kAll =
    "  vdw: {}\n  edl: { psi0: -0.010 }\n  jkr_shifted: {}\n  normal_dissipation: {}\n  sliding: "
    "{}\n"
    "  rolling: {}\n  hydration_wall: {}\n  stokes_drag: {}\n  fluid_torque: {}\n";

struct Run {
  State state;
  std::vector<Contact> contacts;
  std::vector<double> history;
  std::uint64_t builds = 0;
  std::size_t pairs = 0;
  double skin = 0;
};

// A scene stepped to t_end with verlet at dt; skin in R_p (0: adaptive).
Run run(const std::string& domain, const std::string& extra, double skin, double t_end, double dt) {
  Scenario sc = parse_scenario(
      fmt::format("scenario: t\nseed: 3\ndomain: {}\ninteractions:\n{}{}integrator: {{kind: "
                  "verlet, dt: {:.17g}}}\nnumerics: {{neighbor_skin: {:.17g}}}\n",
                  domain, kAll, extra, dt, skin),
      "<test>");
  auto scene = Scene::build(compose(sc), true);
  auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  in->advance_to(*scene, t_end);
  return {scene->state,
          scene->contacts(),
          scene->history,
          scene->neighbor_builds(),
          scene->neighbor_pairs(),
          scene->neighbor_skin()};
}

bool same_bits(const Eigen::ArrayXd& a, const Eigen::ArrayXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index k = 0; k < a.size(); ++k)
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
  return true;
}

void check_same_run(const Run& a, const Run& b) {
  CHECK(same_bits(a.state.x, b.state.x));
  CHECK(same_bits(a.state.y, b.state.y));
  CHECK(same_bits(a.state.vx, b.state.vx));
  CHECK(same_bits(a.state.vy, b.state.vy));
  CHECK(same_bits(a.state.omega, b.state.omega));
  if (a.state.three_d()) {
    CHECK(same_bits(a.state.z, b.state.z));
    CHECK(same_bits(a.state.vz, b.state.vz));
    CHECK(same_bits(a.state.omega_x, b.state.omega_x));
    CHECK(same_bits(a.state.omega_y, b.state.omega_y));
  }
  REQUIRE(a.contacts.size() == b.contacts.size());
  for (std::size_t k = 0; k < a.contacts.size(); ++k) {
    CHECK(a.contacts[k].i == b.contacts[k].i);
    CHECK(a.contacts[k].j == b.contacts[k].j);
  }
  CHECK(a.history == b.history);
}

// The cell stepped 4e-7 s at dt = 1e-10 s with the adaptive skin, 0.03 R_p
// and 0.4 R_p: contacts formed, the lists differed, the runs did not.
void check_any_skin(const std::string& cell, const std::string& extra) {
  const Run adaptive = run(cell, extra, 0, 4e-7, 1e-10);
  const Run narrow = run(cell, extra, 0.03, 4e-7, 1e-10);
  const Run wide = run(cell, extra, 0.4, 4e-7, 1e-10);
  CAPTURE(adaptive.builds);
  CAPTURE(narrow.builds);
  CAPTURE(wide.builds);
  CHECK(adaptive.contacts.size() > 0);
  // The skins made different lists, built at different times.
  CHECK(narrow.builds > 2 * wide.builds);
  CHECK(narrow.pairs < wide.pairs);
  check_same_run(adaptive, narrow);
  check_same_run(adaptive, wide);
}

}  // namespace

TEST_CASE("neighbour skin: a sheared 2D cell with contacts runs the same bit for bit at any skin") {
  // 230 discs at G = 6e5 s^-1 for 4e-7 s (4000 steps): contacts form, and
  // the list is built tens of times at the narrow skins.
  check_any_skin("{ kind: shear_cell_2d, L: 3e-6, phi: 0.4, G: 6e5 }", "");
}

TEST_CASE("neighbour skin: a 3D Lees-Edwards cell runs the same bit for bit at any skin") {
  // Bulk shear at G = 2e6 s^-1: the images slide by a tenth of the box in
  // 4e-7 s, and the list is rebuilt at the moving offset.
  check_any_skin("{ kind: lees_edwards_3d, L: 0.8e-6, H: 0.6e-6, W: 0.6e-6, phi: 0.4, G: 2e6 }",
                 "  twisting: {}\n");
}

TEST_CASE("neighbour skin: it widens under fast shear and narrows where a list outlasts its use") {
  const double R_p = 50e-9, start = 0.05 * R_p;
  // G = 6e6 s^-1 at dt = 1e-10 s: a list of skin 0.05 R_p lasts about 25
  // steps; the skin widens, here to its bound of 0.5 R_p (where a list
  // lasts about 90).
  const Run fast = run("{ kind: shear_cell_2d, L: 3e-6, phi: 0.4, G: 6e6 }", "", 0, 3e-7, 1e-10);
  CAPTURE(fast.builds);
  CHECK(fast.skin > 2 * start);
  CHECK(fast.builds < 3000 / 30);
  // G = 6e4 s^-1: a list lasts thousands of steps; each next one is
  // narrower, down to the bound of 0.02 R_p.
  const Run slow = run("{ kind: shear_cell_2d, L: 3e-6, phi: 0.4, G: 6e4 }", "", 0, 1.5e-6, 1e-10);
  CAPTURE(slow.builds);
  CHECK(slow.skin < start);
  CHECK(slow.skin >= 0.02 * R_p * (1 - 1e-12));
  // A fixed skin stays.
  CHECK(run("{ kind: shear_cell_2d, L: 3e-6, phi: 0.4, G: 6e6 }", "", 0.1, 1e-8, 1e-10).skin ==
        doctest::Approx(0.1 * R_p).epsilon(1e-15));
}
