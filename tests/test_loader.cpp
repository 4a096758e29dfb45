// Model loader: values read, defaults, topology and tree array, and one test per validation rule
// (the files in tests/data/models/bad/, each with its expected key path, line and message).
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kanegen/model/loader.hpp"
#include "kanegen/model/sha256.hpp"

namespace fs = std::filesystem;
using namespace kanegen;

namespace {

std::string data_path(const std::string& rel) { return std::string(KANEGEN_TEST_DATA) + "/models/" + rel; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `f`, which must throw ModelError, and returns it.
template <class F>
ModelError expect_model_error(F&& f) {
  try {
    f();
  } catch (const ModelError& e) {
    return e;
  }
  FAIL("no ModelError thrown");
  throw std::logic_error("unreachable");
}

ModelError load_error(const std::string& text, const std::string& name = "inline.yaml") {
  return expect_model_error([&] { load_model_from_string(text, name); });
}

const char* kRigidTail = "joints:\n  - {name: j1, parent: ground, child: hub}\n";

}  // namespace

TEST_CASE("every bundled model loads", "[loader]") {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(std::string(KANEGEN_SOURCE_DIR) + "/models")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    INFO(entry.path().string());
    Model m;
    REQUIRE_NOTHROW(m = load_model(entry.path().string()));
    CHECK(!m.bodies.empty());
    CHECK(m.joints.size() == m.bodies.size());
    for (const auto& s : m.scenarios) CHECK_NOTHROW(with_scenario(m, s.name));
  }
  CHECK(count >= 3);
}

TEST_CASE("the example in models/README.md loads", "[loader]") {
  const std::string readme = read_text(std::string(KANEGEN_SOURCE_DIR) + "/models/README.md");
  const std::string open = "## Example\n\n```yaml\n";
  const auto begin = readme.find(open);
  REQUIRE(begin != std::string::npos);
  const auto end = readme.find("```", begin + open.size());
  REQUIRE(end != std::string::npos);
  const Model m = load_model_from_string(readme.substr(begin + open.size(), end - begin - open.size()), "README.md");
  CHECK(m.name == "spinning_blade");
  CHECK(m.bodies.size() == 2);
  CHECK(m.scenario("run") != nullptr);
}

TEST_CASE("kane_beam.yaml holds the values of the formulation note", "[loader]") {
  const Model m = load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/kane_beam.yaml");
  REQUIRE(m.bodies.size() == 2);
  CHECK(m.bodies[0].name == "hub");
  const Body& beam = m.bodies[1];
  REQUIRE(beam.is_beam());
  REQUIRE(beam.segments.size() == 1);
  const BeamSegment& s = beam.segments[0];
  // Formulation note, section 4: EA = 2.8e7 N, EI = 1.4e4 N m^2, rho A = 1.2 kg/m; the products
  // of decimal inputs carry one rounding each, hence the relative 1e-14.
  CHECK(s.E * s.A == Approx(2.8e7).epsilon(1e-14));
  CHECK(s.E * s.I3 == Approx(1.4e4).epsilon(1e-14));
  CHECK(s.rho * s.A == Approx(1.2).epsilon(1e-14));
  CHECK(beam.beam_length() == 10.0);
  CHECK(s.elements == 10);
  CHECK(beam.modes.axial == 2);
  CHECK(beam.modes.bending12 == 3);
  CHECK(beam.modes.bending13 == 3);
  CHECK(beam.modes.torsion == 0);
  CHECK(m.joints[0].rotation[2].mode == DofMode::Prescribed);
  CHECK(m.joints[0].rotation[2].profile == "hub_angle");
  for (const auto& d : m.joints[1].rotation) CHECK(d.mode == DofMode::Locked);
  for (const auto& d : m.joints[1].translation) CHECK(d.mode == DofMode::Locked);
  const Profile& p = m.profiles.at("hub_angle");
  CHECK(p.type == ProfileType::SpinUp);
  CHECK(p.rate == 6.0);
  CHECK(p.duration == 15.0);
  for (const char* name : {"spin_up_6", "spin_up_4", "spin_up_10", "spin_up_6_no_stiffening"}) {
    INFO(name);
    CHECK(m.scenario(name) != nullptr);
  }
  const Model slow = with_scenario(m, "spin_up_4_no_stiffening");
  CHECK(slow.profiles.at("hub_angle").rate == 4.0);
  CHECK_FALSE(slow.options.geometric_stiffening);
  CHECK(m.options.geometric_stiffening);  // the original is untouched
  REQUIRE(m.sensors.size() == 1);
  CHECK(m.sensors[0].arc_length == 10.0);
}

TEST_CASE("defaults of a minimal model", "[loader]") {
  const Model m = load_model(data_path("good/minimal.yaml"));
  CHECK(m.name == "minimal");
  CHECK(m.gravity == Vec3::Zero());
  CHECK(m.options.geometric_stiffening);
  REQUIRE(m.bodies.size() == 1);
  const Body& b = m.bodies[0];
  CHECK(b.mass == 2.5);
  CHECK(b.com == Vec3::Zero());
  CHECK(b.inertia == Vec3(1, 2, 3).asDiagonal().toDenseMatrix());
  const Joint& j = m.joints[0];
  CHECK(j.parent == "ground");
  CHECK(j.position == Vec3::Zero());
  CHECK_FALSE(j.on_beam);
  CHECK(j.R_PJ == Mat3::Identity());
  CHECK(j.rotation_order == std::array<int, 3>{0, 1, 2});
  for (int a = 0; a < 3; ++a) {
    CHECK(j.rotation[a].mode == DofMode::Locked);
    CHECK(j.rotation[a].initial == 0.0);
    CHECK(j.translation[a].mode == DofMode::Locked);
  }
  CHECK(m.scenarios.empty());
  CHECK_FALSE(m.renumbered);
  CHECK(m.tree.n == 1);
  CHECK(m.body_number("hub") == 1);
  CHECK(m.body_number("ground") == 0);
  CHECK(m.body_number("nothing") == -1);
  CHECK(m.file == data_path("good/minimal.yaml"));
  CHECK(m.content_hash == sha256_hex(read_text(data_path("good/minimal.yaml"))));
}

TEST_CASE("every key of the format is read", "[loader]") {
  const Model m = load_model(data_path("good/all_features.yaml"));
  CHECK(m.name == "everything");
  CHECK(m.gravity == Vec3(0, 0, -9.81));
  CHECK_FALSE(m.options.geometric_stiffening);
  // Paper order: hub (on the ground), blade, tipmass; the file lists the blade first.
  REQUIRE(m.bodies.size() == 3);
  CHECK(m.bodies[0].name == "hub");
  CHECK(m.bodies[1].name == "blade");
  CHECK(m.bodies[2].name == "tipmass");
  CHECK(m.bodies[0].file_index == 1);
  CHECK(m.bodies[1].file_index == 0);
  CHECK(m.renumbered);

  const Body& hub = m.bodies[0];
  CHECK(hub.com == Vec3(0.1, 0.2, 0.3));
  Mat3 I_hub;
  I_hub << 2.0, 0.1, 0.2, 0.1, 3.0, 0.3, 0.2, 0.3, 4.0;
  CHECK(hub.inertia == I_hub);
  REQUIRE(hub.points.size() == 1);
  CHECK(hub.points[0].position == Vec3(8, 0, 0));
  Mat3 I_tip;
  I_tip << 0.01, 0.001, 0.0, 0.001, 0.02, 0.0, 0.0, 0.0, 0.025;
  CHECK(m.bodies[2].inertia == I_tip);

  const Body& blade = m.bodies[1];
  CHECK(blade.mass_model == BeamMassModel::Consistent);
  CHECK(blade.modal_damping == 0.02);
  CHECK(blade.modes.axial == 2);
  CHECK(blade.modes.torsion == 1);
  CHECK(blade.modes.bending12 == 4);
  CHECK(blade.modes.bending13 == 3);
  REQUIRE(blade.segments.size() == 2);
  const BeamSegment& s0 = blade.segments[0];
  CHECK(s0.length == 6.0);
  CHECK(s0.E == 7e10);
  CHECK(s0.G == 2.7e10);
  CHECK(s0.I3 == 3e-7);
  CHECK(s0.J == 4.5e-7);
  CHECK(s0.k2 == 2.0);
  CHECK(s0.k3 == 1.5);
  CHECK(s0.elements == 3);
  const BeamSegment& s1 = blade.segments[1];
  CHECK(s1.E == 7e10);           // written +7.0E+10
  CHECK(s1.J == s1.I2 + s1.I3);  // default
  CHECK(s1.k2 == 0.0);
  CHECK(blade.beam_length() == 10.0);
  REQUIRE(blade.points.size() == 1);
  CHECK(blade.points[0].position == Vec3(5, 0, 0));

  const Joint& jh = m.joints[0];
  CHECK(jh.name == "hub_joint");
  const Mat3 R_expected = Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix();
  CHECK((jh.R_PJ - R_expected).cwiseAbs().maxCoeff() < 1e-15);  // same formula, exact up to normalising [0,0,2]
  CHECK(jh.rotation_order == std::array<int, 3>{2, 0, 1});
  CHECK(jh.rotation[0].mode == DofMode::Free);
  CHECK(jh.rotation[1].mode == DofMode::Free);
  CHECK(jh.rotation[1].initial == 0.1);
  CHECK(jh.rotation[1].initial_rate == -0.2);
  CHECK(jh.rotation[2].mode == DofMode::Prescribed);
  CHECK(jh.rotation[2].profile == "hub_angle");
  CHECK(jh.translation[0].mode == DofMode::Locked);
  CHECK(jh.translation[0].initial == 0.25);
  const Joint& jr = m.joints[1];
  CHECK(jr.position == Vec3(8, 0, 0));
  Mat3 R_root;
  R_root << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // rows as written
  CHECK(jr.R_PJ == R_root);
  const Joint& jt = m.joints[2];
  CHECK(jt.on_beam);
  CHECK(jt.arc_length == 5.0);
  CHECK(jt.translation[2].profile == "deploy");

  REQUIRE(m.profiles.size() == 5);
  const Profile& hp = m.profiles.at("hub_angle");
  CHECK(hp.q0 == 0.5);
  CHECK(hp.t0 == 1.0);
  const Profile& dp = m.profiles.at("deploy");
  CHECK(dp.type == ProfileType::SmoothRamp);
  CHECK(dp.q0 == 3.14159);
  CHECK(dp.q1 == 1.5708);
  CHECK(m.profiles.at("c").value == 1.5);
  CHECK(m.profiles.at("p").coefficients == std::vector<double>{0, 1, 0.5});
  CHECK(m.profiles.at("p").t0 == 2.0);
  const Profile& sp = m.profiles.at("s");
  CHECK(sp.type == ProfileType::Sine);
  CHECK(sp.amplitude == 0.1);
  CHECK(sp.omega == 2.0);
  CHECK(sp.phase == 0.3);
  CHECK(sp.offset == -1.0);

  REQUIRE(m.loads.size() == 3);
  CHECK(m.loads[0].kind == LoadKind::Force);
  CHECK(m.loads[0].point == Vec3(10, 0, 0));
  CHECK(m.loads[0].frame == LoadFrame::World);
  CHECK(m.loads[0].profile == "c");
  CHECK(m.loads[1].kind == LoadKind::Torque);
  CHECK(m.loads[1].frame == LoadFrame::Body);
  CHECK(m.loads[1].point == Vec3::Zero());
  CHECK(m.loads[2].point == Vec3(8, 0, 0));

  REQUIRE(m.sensors.size() == 4);
  CHECK(m.sensors[0].arc_length == 10.0);
  CHECK(m.sensors[1].arc_length == 2.5);
  CHECK(m.sensors[2].kind == SensorKind::Position);
  CHECK(m.sensors[2].point == Vec3(1, 0, 0));
  CHECK(m.sensors[3].point == Vec3(5, 0, 0));

  REQUIRE(m.scenarios.size() == 3);
  CHECK(m.scenario("stiff")->integrator == "cvode-bdf");
  const Scenario* sc = m.scenario("spin_up");
  REQUIRE(sc);
  CHECK(sc->t_end == 30.0);
  CHECK(sc->output_dt == 0.01);
  CHECK(sc->rtol == 1e-8);
  CHECK(sc->atol == 1e-10);
  CHECK(sc->integrator == "dopri5");
  REQUIRE(sc->geometric_stiffening.has_value());
  CHECK(*sc->geometric_stiffening);
  const Scenario* d = m.scenario("defaults");
  REQUIRE(d);
  // Left out: unset, so the run's defaults apply (scenario_options(), tested in test_simulation_driver.cpp).
  CHECK_FALSE(d->t_end.has_value());
  CHECK_FALSE(d->rtol.has_value());
  CHECK_FALSE(d->geometric_stiffening.has_value());

  const Model ms = with_scenario(m, "spin_up");
  CHECK(ms.profiles.at("hub_angle").rate == 4.0);
  CHECK(ms.profiles.at("hub_angle").duration == 12.0);
  CHECK(ms.profiles.at("hub_angle").q0 == 0.0);  // rebinding replaces the whole profile
  CHECK(ms.options.geometric_stiffening);
  CHECK(ms.profiles.at("deploy").q0 == 3.14159);
}

TEST_CASE("branched tree: paper numbering and tree array", "[loader]") {
  const Model m = load_model(data_path("good/branched_tree.yaml"));
  // Depth-first preorder from the body on the ground, siblings in the order of the bodies list
  // (arm_b is listed before arm_a): base 1, arm_b 2, hand_b 3, arm_a 4, hand_a 5, finger 6.
  const std::vector<std::string> expected = {"base", "arm_b", "hand_b", "arm_a", "hand_a", "finger"};
  REQUIRE(m.bodies.size() == expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    CHECK(m.bodies[k].name == expected[k]);
    CHECK(m.joints[k].child == expected[k]);
  }
  CHECK(m.renumbered);
  CHECK(m.joints[1].position == Vec3(0, 1, 0));
  CHECK(m.joints[2].position == Vec3(2, 0, 0));  // at: end of arm_b
  CHECK(m.joints[4].on_beam);
  CHECK(m.joints[4].arc_length == 3.0);  // at: tip of arm_a

  // By hand from the paper's definition (Sec. II): Gamma^1(k) is the parent, Gamma^i the
  // parent of Gamma^(i-1), zero past the ground; H(k) the largest h with Gamma^h(k) != 0.
  const TreeArray& t = m.tree;
  REQUIRE(t.n == 6);
  const std::vector<int> H = {0, 0, 1, 2, 1, 2, 3};
  const std::vector<std::vector<int>> gamma = {
      {0, 1, 2, 3, 4, 5, 6},  // Gamma^0(k) = k
      {0, 0, 1, 2, 1, 4, 5},  // Gamma^1
      {0, 0, 0, 1, 0, 1, 4},  // Gamma^2
      {0, 0, 0, 0, 0, 0, 1},  // Gamma^3
  };
  for (int k = 1; k <= 6; ++k) {
    INFO("k = " << k);
    CHECK(t.H[static_cast<std::size_t>(k)] == H[static_cast<std::size_t>(k)]);
    CHECK(t.parent[static_cast<std::size_t>(k)] == gamma[1][static_cast<std::size_t>(k)]);
    for (std::size_t i = 0; i < gamma.size(); ++i)
      CHECK(t.gamma[i][static_cast<std::size_t>(k)] == gamma[i][static_cast<std::size_t>(k)]);
    for (std::size_t i = gamma.size(); i < t.gamma.size(); ++i) CHECK(t.gamma[i][static_cast<std::size_t>(k)] == 0);
  }
  CHECK(t.path(6) == std::vector<int>{6, 5, 4, 1});
  CHECK(t.children[1] == std::vector<int>{2, 4});
  for (int k = 1; k <= 6; ++k) CHECK(m.body_number(expected[static_cast<std::size_t>(k - 1)]) == k);
}

TEST_CASE("bad model files: each reports its error with location and expectation", "[loader]") {
  int files = 0;
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(data_path("bad")))
    if (entry.path().extension() == ".yaml") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    ++files;
    const std::string text = read_text(p.string());
    // Header: "# path: KEY.PATH", "# expect: fragment" (one or more), optional "# line: N";
    // otherwise the expected line is the one ending in the marker "#<-".
    std::string key_path;
    std::vector<std::string> fragments;
    int line = -1, lineno = 0;
    bool have_path = false;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) {
      ++lineno;
      if (l.rfind("# path:", 0) == 0) {
        key_path = l.size() > 8 ? l.substr(8) : "";
        have_path = true;
      } else if (l.rfind("# expect: ", 0) == 0) {
        fragments.push_back(l.substr(10));
      } else if (l.rfind("# line: ", 0) == 0) {
        line = std::stoi(l.substr(8));
      } else if (l.size() >= 3 && l.compare(l.size() - 3, 3, "#<-") == 0) {
        line = lineno;
      }
    }
    DYNAMIC_SECTION(p.filename().string()) {
      REQUIRE(have_path);  // a file without its expectations would test nothing
      REQUIRE(!fragments.empty());
      REQUIRE(line >= 0);
      const ModelError e = expect_model_error([&] { load_model(p.string()); });
      INFO(e.what());
      CHECK(e.where().file == p.string());
      CHECK(e.where().key_path == key_path);
      CHECK(e.where().line == line);
      if (line > 0) CHECK(e.where().column > 0);
      CHECK(!e.expected().empty());
      const std::string what = e.what();
      CHECK(what.find(p.string()) == 0);
      CHECK(what.find("; expected ") != std::string::npos);
      for (const auto& f : fragments) {
        INFO("fragment: " << f);
        CHECK(what.find(f) != std::string::npos);
      }
    }
  }
  CHECK(files >= 60);
}

TEST_CASE("message format: file, line, column, key path, problem, expected", "[loader]") {
  const ModelError e = load_error(
      "bodies:\n"
      "  - name: blade\n"
      "    type: beam\n"
      "    segments:\n"
      "      - {lenght: 2.0, E: 7e10, rho: 3000, A: 4e-4, I2: 2e-7, I3: 2e-7, elements: 4}\n",
      "m.yaml");
  CHECK(std::string(e.what()) ==
        "m.yaml:5:10: bodies[0].segments[0].lenght: unknown key 'lenght' in a beam segment (did you mean "
        "'length'?); expected one of 'length', 'E', 'G', 'rho', 'A', 'I2', 'I3', 'J', 'k2', 'k3' or 'elements'");
}

TEST_CASE("numbers: YAML 1.2 floats accepted, non-numbers and non-finite rejected", "[loader]") {
  auto mass_model = [](const std::string& mass) {
    return "bodies:\n  - {name: hub, type: rigid, mass: " + mass + ", inertia: [1, 1, 1]}\n" + kRigidTail;
  };
  CHECK(load_model_from_string(mass_model("7e10"), "m.yaml").bodies[0].mass == 7e10);
  CHECK(load_model_from_string(mass_model("1e-8"), "m.yaml").bodies[0].mass == 1e-8);
  CHECK(load_model_from_string(mass_model("+2.5"), "m.yaml").bodies[0].mass == 2.5);
  CHECK(load_model_from_string(mass_model("3"), "m.yaml").bodies[0].mass == 3.0);
  CHECK(load_model_from_string(mass_model(".5"), "m.yaml").bodies[0].mass == 0.5);
  for (const char* bad : {".inf", "-.inf", ".NaN", "1e999"}) {
    INFO(bad);
    const ModelError e = load_error(mass_model(bad));
    CHECK(e.where().key_path == "bodies[0].mass");
    CHECK(e.expected() == "a finite number");
  }
  for (const char* bad : {"abc", "'2.0'", "1.0.0", "+-1", "0x10", "[1]", "{a: 1}", "''"}) {
    INFO(bad);
    const ModelError e = load_error(mass_model(bad));
    CHECK(e.where().key_path == "bodies[0].mass");
    CHECK(e.expected().find("a number") == 0);
  }
}

TEST_CASE("YAML syntax errors carry the parser's position", "[loader]") {
  const ModelError e = load_error("bodies:\n  - {name: hub, type: rigid\n", "s.yaml");
  CHECK(e.problem().find("YAML syntax error") == 0);
  CHECK(e.where().file == "s.yaml");
  CHECK(e.where().line >= 2);
  CHECK(e.where().column > 0);
  // A tab in indentation, a map value on a plain scalar and deep nesting are syntax errors too.
  CHECK(load_error("bodies:\n\t- x\n").problem().find("YAML syntax error") == 0);
  CHECK(load_error("name: a: b\n").problem().find("YAML syntax error") == 0);
  CHECK(load_error(std::string(5000, '[')).problem().find("YAML syntax error") == 0);
}

TEST_CASE("did-you-mean suggestions come from the edit distance", "[loader]") {
  auto joint_key = [](const std::string& key) {
    return "bodies:\n  - {name: hub, type: rigid, mass: 1, inertia: [1, 1, 1]}\n"
           "joints:\n  - {name: j1, parent: ground, child: hub, " +
           key + ": free}\n";
  };
  CHECK(std::string(load_error(joint_key("rotation_ordre")).what()).find("did you mean 'rotation_order'?") !=
        std::string::npos);
  CHECK(std::string(load_error(joint_key("R1")).what()).find("did you mean 'r1'?") != std::string::npos);
  // Nothing close: no suggestion, but the list of valid keys.
  const ModelError far = load_error(joint_key("xyzzy"));
  CHECK(std::string(far.what()).find("did you mean") == std::string::npos);
  CHECK(far.expected().find("'orientation'") != std::string::npos);
}

TEST_CASE("YAML anchors and aliases may share definitions", "[loader]") {
  const Model m = load_model_from_string(
      "bodies:\n"
      "  - name: a\n    type: beam\n    segments:\n"
      "      - &seg {length: 2.0, E: 7e10, rho: 3000, A: 4e-4, I2: 2e-7, I3: 2e-7, elements: 4}\n"
      "      - *seg\n"
      "joints:\n  - {name: j1, parent: ground, child: a}\n",
      "alias.yaml");
  REQUIRE(m.bodies[0].segments.size() == 2);
  CHECK(m.bodies[0].beam_length() == 4.0);
  CHECK(m.bodies[0].segments[1].elements == 4);
}

TEST_CASE("unknown scenario in with_scenario", "[loader]") {
  const Model m = load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/kane_beam.yaml");
  const ModelError e = expect_model_error([&] { with_scenario(m, "spin_up_5"); });
  CHECK(e.where().key_path == "scenarios");
  CHECK(e.problem().find("unknown scenario 'spin_up_5'") == 0);
  CHECK(e.expected().find("'spin_up_6'") != std::string::npos);
}

TEST_CASE("missing file, directory", "[loader]") {
  const ModelError e = expect_model_error([] { load_model("/nonexistent/model.yaml"); });
  CHECK(e.where().file == "/nonexistent/model.yaml");
  CHECK(e.problem() == "cannot open the model file");
  CHECK(expect_model_error([] { load_model(KANEGEN_TEST_DATA); }).problem() == "is a directory");
}

TEST_CASE("a key given twice in one map", "[loader]") {
  const ModelError e =
      load_error("bodies:\n  - name: hub\n    type: rigid\n    mass: 1\n    mass: 2\n    inertia: [1, 1, 1]\n" +
                 std::string(kRigidTail));
  CHECK(e.where().key_path == "bodies[0].mass");
  CHECK(e.where().line == 5);
  CHECK(e.problem() == "duplicate key 'mass'");
}

TEST_CASE("SHA-256 matches the FIPS 180-4 test vectors", "[loader]") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Padding edge: 55 and 56 bytes need one and two final blocks (cross-checked with sha256sum).
  CHECK(sha256_hex(std::string(55, 'a')) == "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  CHECK(sha256_hex(std::string(56, 'a')) == "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
}

TEST_CASE("options.membrane selects the membrane energy behind stiffening", "[loader]") {
  const std::string base = std::string(KANEGEN_SOURCE_DIR) + "/models/kane_beam.yaml";
  std::ifstream in(base);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  CHECK(kanegen::load_model_from_string(text, "kane_beam.yaml").options.membrane == kanegen::MembraneEnergy::Condensed);
  const std::string key = "geometric_stiffening: true";
  const auto at = text.find(key);
  REQUIRE(at != std::string::npos);
  std::string cubic = text, wrong = text;
  cubic.insert(at + key.size(), "\n  membrane: cubic");
  wrong.insert(at + key.size(), "\n  membrane: quartic");
  CHECK(kanegen::load_model_from_string(cubic, "kane_beam.yaml").options.membrane == kanegen::MembraneEnergy::Cubic);
  try {
    kanegen::load_model_from_string(wrong, "kane_beam.yaml");
    FAIL("no error for an unknown membrane energy");
  } catch (const kanegen::ModelError& e) {
    CHECK(std::string(e.what()).find("options.membrane") != std::string::npos);
  }
}
