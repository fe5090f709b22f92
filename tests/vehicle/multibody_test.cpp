// Multibody vehicles (vbi/vehicle/multibody_spec.hpp, multibody_file.hpp, vehicle.hpp) against
// references worked out by hand: the static axle loads of a statically determinate layout, the
// weight carried, the hinge held by every state, the columns of eliminated coordinates, the start
// in equilibrium on a rough road; and every bad input with the section it names.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <numeric>
#include <unistd.h>
#include <string>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/vehicle/multibody_file.hpp"
#include "vbi/vehicle/vehicle.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

namespace {

const MultibodySpec& preset(const std::string& name) {
  const VehiclePreset* p = find_vehicle_preset(name);
  REQUIRE(p != nullptr);
  const auto m = multibody_of(*p);
  REQUIRE(m);
  return *m;
}

double total_mass(const MultibodySpec& m) {
  double sum = 0.0;
  for (const BodySpec& b : m.bodies) sum += b.mass;
  for (const AxleSpec& a : m.axles) sum += a.mass;
  return sum;
}

/// A tractor and a trailer hinged at x = -3.5, three axles (tests/support/two_body_vehicle.ini,
/// the hostile inputs' good file).
const std::string good_text = [] {
  std::ifstream in(std::string(VBI_SOURCE_DIR) + "/tests/support/two_body_vehicle.ini");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}();

/// good_text with `from` replaced by `to` (once).
std::string with(const std::string& from, const std::string& to) {
  std::string t = good_text;
  const auto at = t.find(from);
  REQUIRE(at != std::string::npos);
  return t.replace(at, from.size(), to);
}

/// The message of the SpecError `text` raises.
std::string fault_of(const std::string& text) {
  try {
    (void)Vehicle(parse_multibody(text, "test.ini"));
  } catch (const SpecError& e) {
    CHECK(e.key() == "vehicle.file");
    return e.value() + ": " + e.allowed();
  }
  FAIL("no SpecError for the text");
  return {};
}

}  // namespace

TEST_CASE("multibody: the statically determinate tandem truck carries its loads as by hand",
          "[vehicle]") {
  const MultibodySpec& m = preset("tandem_truck");
  const Vehicle v(m);
  // The frame (18 t at x = -3.2) rests on the steer suspension (x = 0) and the bogie pivot
  // (x = -5): a beam on two supports, the steer axle taking 1.8/5 of it (moments about the
  // pivot). The bogie (0.4 t at its pivot) shares its load equally between its two axles
  // (x = -4.35, -5.65, symmetric about the pivot).
  const double g = m.gravity;
  const double steer = (18000 * 1.8 / 5.0 + 700) * g;
  const double rear = ((18000 * 3.2 / 5.0 + 400) / 2 + 1000) * g;
  REQUIRE(v.n_axles() == 3);
  CHECK(v.static_axle_loads()[0] == Approx(steer).epsilon(1e-12));
  CHECK(v.static_axle_loads()[1] == Approx(rear).epsilon(1e-12));
  CHECK(v.static_axle_loads()[2] == Approx(rear).epsilon(1e-12));
  CHECK(v.n_dofs() == 6);  // 2 bodies × (bounce, pitch) + 3 axles − 1 hinge
  CHECK(v.length() == Approx(5.65).epsilon(1e-15));
}

TEST_CASE("multibody: the presets carry their whole weight and keep each tyre on its own DOF",
          "[vehicle]") {
  for (const std::string name : {"tractor_semitrailer", "tandem_truck"}) {
    const MultibodySpec& m = preset(name);
    const Vehicle v(m);
    const std::vector<double>& w = v.static_axle_loads();
    INFO(name);
    CHECK(std::accumulate(w.begin(), w.end(), 0.0) ==
          Approx(total_mass(m) * m.gravity).epsilon(1e-12));
    for (int i = 0; i < v.n_axles(); ++i) {
      // The tyre's DOF is the axle's own coordinate (a unit row of T).
      const VehicleCoordinate& c = v.coordinates()[v.coordinates().size() - v.n_axles() + i];
      CHECK(c.axle == i);
      CHECK(c.dof == v.axle_dof(i));
      CHECK(v.axle(i).tyre_stiffness > 0);
    }
    for (int i = 1; i < v.n_axles(); ++i)
      CHECK(v.distance_behind_front(i) > v.distance_behind_front(i - 1));
  }
}

TEST_CASE("multibody: every DOF vector keeps the bodies together at the hinge", "[vehicle]") {
  const Vehicle v(parse_multibody(good_text, "good"));
  REQUIRE(v.n_dofs() == 6);  // 2 bodies × (bounce, pitch) + 3 axles − 1 hinge
  // B q = y_1 + (x_h − x_1) θ_1 − y_2 − (x_h − x_2) θ_2 = 0 for q = T p, any p.
  Vector b = Vector::Zero(7);
  b << 1.0, -3.5 + 1.5, -1.0, -(-3.5 + 9.0), 0, 0, 0;
  const Vector residual = b.transpose() * v.coordinate_map();
  CHECK(residual.cwiseAbs().maxCoeff() < 1e-14);
  // The eliminated coordinate is the trailer's bounce (the second body's, as preferred).
  const auto& coords = v.coordinates();
  REQUIRE(coords[2].name == "body2");
  CHECK(coords[2].dof == -1);
  CHECK(v.describe_dof(0) == "the bounce of body1 (tractor)");
  CHECK(v.is_rotation(1));
}

TEST_CASE("multibody: the columns of a hinged body are its coordinates in every row",
          "[vehicle]") {
  Config config;
  config.set("vehicle.model", "tractor_semitrailer");
  config.set("output.vehicle_dofs", "all");
  config.set("road.profile", "iso8608");
  config.set("vehicle.start", "-3");
  config.set("solver.end", "0.6");
  const Scenario s = read_scenario(config);
  const CrossingResult r = simulate_crossing(s);
  const HistoryTable& h = r.history;
  // The hinge at x = -2.65: y2 = y1 + (x_h − x1) θ1 − (x_h − x2) θ2 for displacement, velocity
  // and acceleration (tractor centre of mass at -0.5, semitrailer at -8.8).
  for (const std::string rate : {"_disp", "_vel", "_acc"}) {
    const std::string pitch = rate == "_disp" ? "_pitch_disp" : "_pitch" + rate;
    const auto y1 = h.column("body1" + rate), th1 = h.column("body1" + pitch),
               y2 = h.column("body2" + rate), th2 = h.column("body2" + pitch);
    double worst = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < y1.size(); ++k) {
      worst = std::max(worst, std::abs(y2[k] - (y1[k] + (-2.65 + 0.5) * th1[k] -
                                                (-2.65 + 8.8) * th2[k])));
      scale = std::max(scale, std::abs(y2[k]));
    }
    INFO(rate << ": worst " << worst << " of " << scale);
    CHECK(scale > 0.0);
    CHECK(worst <= 1e-12 * scale);
  }
}

TEST_CASE("multibody: the tractor-semitrailer starts in equilibrium on a rough road",
          "[vehicle]") {
  Config config;
  config.set("vehicle.model", "tractor_semitrailer");
  config.set("road.profile", "iso8608");
  config.set("road.class", "C");
  config.set("vehicle.start", "-2");
  config.set("solver.end", "0.05");
  const Scenario s = read_scenario(config);
  const CrossingResult r = simulate_crossing(s);
  const HistoryTable& h = r.history;
  const MultibodySpec& m = preset("tractor_semitrailer");
  double contact = 0.0, largest_acc = 0.0;
  for (std::size_t c = 0; c < h.n_columns(); ++c) {
    const std::string& name = h.columns()[c];
    if (name.rfind("contact", 0) == 0) contact += h(0, c);
    const bool vehicle_column = name.rfind("body", 0) == 0 || name.rfind("axle", 0) == 0;
    if (vehicle_column && name.size() > 4 && name.compare(name.size() - 4, 4, "_acc") == 0)
      largest_acc = std::max(largest_acc, std::abs(h(0, c)));
  }
  // The road is not flat under the wheels (class C), so the loads redistribute among the
  // trailer's three axles, but their sum is the weight and nothing accelerates at t = 0.
  CHECK(contact == Approx(total_mass(m) * m.gravity).epsilon(1e-9));
  CHECK(largest_acc < 1e-9);
  double spread = 0.0;
  for (int i = 0; i < 5; ++i)
    spread = std::max(spread, std::abs(h(0, h.column_index("contact" + std::to_string(i + 1) +
                                                             "_force")) -
                                       r.static_axle_loads[i]));
  CHECK(spread > 1.0);  // [N]: the rough road does change the individual loads
}

TEST_CASE("multibody: bad vehicle data name the section and the key", "[vehicle]") {
  CHECK_NOTHROW(Vehicle(parse_multibody(good_text, "good")));
  const auto says = [](const std::string& text, const std::string& part) {
    const std::string message = fault_of(text);
    INFO(message);
    CHECK(message.find(part) != std::string::npos);
  };
  says(with("x = -3.5", "x = -20"), "[hinge.fifth] x = -20");        // hinge outside the bodies
  says(with("body = trailer", "body = dolly"), "[axle.rear] body = dolly");  // not attached
  says(with("mass = 20000", "mass = -20000"), "[body.trailer] mass");         // negative mass
  says(with("suspension_stiffness = 4e5", "suspension_stiffness = -4e5"),
       "[axle.steer] suspension_stiffness");  // negative stiffness
  says(good_text.substr(0, good_text.find("[axle.rear]")), "mechanism");  // trailer unsupported
  says(with("[hinge.fifth]", "[joint.fifth]"), "[joint.fifth]");
  says(with("tyre_stiffness = 1.75e6", "tyre_stifness = 1.75e6"), "tyre_stifness");
  says(with("mass = 700", "mass = heavy"), "[axle.steer] mass = heavy");
  says(with("mass = 700\n", ""), "[axle.steer] mass");  // missing
  says(with("x = -3.8", "x = 0"), "two axles at the same position");
  says(with("bodies = tractor, trailer", "bodies = tractor"), "bodies");
  says(with("bodies = tractor, trailer", "bodies = tractor, tractor"), "two different bodies");
  says(good_text + "[hinge.again]\nbodies = tractor, trailer\nx = -3.5\n", "redundant");
  // The trailer's centre of mass behind its only axle: the fifth wheel would be pulled up and
  // the steer axle lifted.
  says(with("x = -9\n", "x = -14.9\n"), "lift off");
}

TEST_CASE("multibody: a file vehicle and the rigid keys", "[vehicle]") {
  Config config;
  config.set("vehicle.model", "tractor_semitrailer");
  config.set("vehicle.axle_mass", "800");
  CHECK_THROWS_WITH(read_scenario(config), Catch::Contains("vehicle.axle_mass") &&
                                               Catch::Contains("multibody"));
  Config gravity;
  gravity.set("vehicle.model", "tandem_truck");
  gravity.set("vehicle.gravity", "9.80665");
  const Scenario s = read_scenario(gravity);
  CHECK(vehicle_of(s)->multibody->gravity == 9.80665);
}

namespace {

/// `m` as a CSV of rows with 17 significant digits (exact round trip).
void write_matrix(const std::string& path, const Matrix& m) {
  std::ofstream out(path);
  out.precision(17);
  for (Index i = 0; i < m.rows(); ++i)
    for (Index j = 0; j < m.cols(); ++j) out << m(i, j) << (j + 1 < m.cols() ? "," : "\n");
}

/// The half car's matrices (as vbi assembles them) in `folder`, and a vehicle file naming them.
std::string half_car_as_matrices(const std::string& folder) {
  const Vehicle half(find_vehicle_preset("half_car")->spec);
  write_matrix(folder + "/m.csv", half.mass());
  write_matrix(folder + "/c.csv", half.suspension_damping());
  write_matrix(folder + "/k.csv", half.suspension_stiffness());
  const std::string path = folder + "/half_car_matrices.ini";
  std::ofstream(path) << "[matrices]\nmass = m.csv\ndamping = c.csv\nstiffness = k.csv\n"
                         "dofs = body, body_pitch, front, rear\n"
                         "[wheel.rear]\ndof = rear\nx = -2.75\ntyre_stiffness = 1.75e6\n"
                         "[wheel.front]\ndof = front\nx = 2.75\ntyre_stiffness = 1.75e6\n";
  return path;
}

}  // namespace

TEST_CASE("multibody: a vehicle given as its matrices crosses as the same vehicle assembled",
          "[vehicle]") {
  const std::string folder = std::filesystem::temp_directory_path() /
                             ("vbi_matrices_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string file = half_car_as_matrices(folder);
  const auto run = [&](bool matrices) {
    Config config;
    config.set("road.profile", "iso8608");
    config.set("vehicle.start", "-4");
    if (matrices) {
      config.set("vehicle.model", "file");
      config.set("vehicle.file", file);
    }
    return simulate_crossing(read_scenario(config));
  };
  const CrossingResult assembled = run(false), given = run(true);
  REQUIRE(given.history.columns() == assembled.history.columns());
  CHECK(given.static_axle_loads == assembled.static_axle_loads);
  double worst = 0.0;
  for (std::size_t k = 0; k < given.history.n_rows(); ++k)
    for (std::size_t c = 0; c < given.history.n_columns(); ++c)
      worst = std::max(worst, std::abs(given.history(k, c) - assembled.history(k, c)));
  CHECK(worst == 0.0);  // the same matrices, the same arithmetic

  // Faults of the matrices name the section and key.
  const auto fault = [&](const std::string& text) {
    try {
      (void)Vehicle(parse_multibody(text, "m.ini", folder));
    } catch (const SpecError& e) {
      return e.value() + ": " + e.allowed();
    }
    return std::string("accepted");
  };
  const std::string head = "[matrices]\nmass = m.csv\ndamping = c.csv\nstiffness = k.csv\n";
  CHECK_THAT(fault(head + "dofs = body, body_pitch, front, rear\n[wheel.a]\ndof = middle\nx = 0\n"
                          "tyre_stiffness = 1e6\n"),
             Catch::Contains("[wheel.a] dof = middle"));
  CHECK_THAT(fault(head + "dofs = body, front, rear\n[wheel.a]\ndof = front\nx = 0\n"
                          "tyre_stiffness = 1e6\n"),
             Catch::Contains("must be 3 x 3"));
  write_matrix(folder + "/lopsided.csv", Matrix{{1, 2}, {3, 4}});
  CHECK_THAT(fault("[matrices]\nmass = lopsided.csv\ndamping = lopsided.csv\nstiffness = "
                   "lopsided.csv\ndofs = a, b\n[wheel.a]\ndof = a\nx = 0\ntyre_stiffness = 1e6\n"),
             Catch::Contains("symmetric"));
  CHECK_THAT(fault(head + "dofs = body, body_pitch, front, rear\n"), Catch::Contains("[wheel.NAME]"));
  std::filesystem::remove_all(folder);
}
