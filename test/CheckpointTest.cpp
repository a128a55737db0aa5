// Checkpoint and restart: the file holds every particle array exactly, a run restarted from it
// continues as the uninterrupted run does, and a checkpoint of another scene (dimension, particle
// count) or a file that is not one is refused with a message naming the file and both values.
#include "io/Checkpoint.hpp"
#include "io/Scene.hpp"
#include "physics/Simulation.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace plunge;
namespace fs = std::filesystem;

namespace {

std::string example(const std::string& name) {
  return std::string(PLUNGE_SOURCE_DIR) + "/examples/" + name + "/scene.xml";
}

// The dam break at twice the example's spacing, 40 steps: about a second.
SceneInput smallDamBreak(const std::string& spacing = "0.0073", std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), {"Geometry/Particle Spacing=" + spacing, "Time Stepping/Maximum Steps=40"});
  return loadScene(example("dam_break"), overrides);
}

// A scratch folder per test, removed afterwards.
class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("plunge-checkpoint-" + std::string(info->name()) + "-" +
                                        std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // 40 steps in one go against 20, a checkpoint, a restart and 20 more: identical states.
  template <int Dim = 2>
  void checkRestartMatches(const SceneInput& scene, double tolerance = 1e-12);

  fs::path dir_;
};

// max |a - b| over all entries of two views of one shape, relative to max |a|.
template <class View>
double relativeDifference(const View& a, const View& b) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.span(); ++i) {
    diff = std::max(diff, std::abs(a.data()[i] - b.data()[i]));
    scale = std::max(scale, std::abs(a.data()[i]));
  }
  return scale > 0 ? diff / scale : diff;
}

template <class View>
bool identical(const View& a, const View& b) {
  return a.span() == b.span() && std::equal(a.data(), a.data() + a.span(), b.data());
}

void expectMentions(const std::string& msg, const std::vector<std::string>& parts) {
  for (const auto& part : parts) EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
}

}  // namespace

TEST_F(Checkpoint, HoldsEveryParticleArrayAndTheClockExactly) {
  const auto scene = smallDamBreak();
  Simulation<2> sim(*scene.params);
  for (int i = 0; i < 5; ++i) sim.step();
  const std::string file = path("checkpoint.h5");
  writeCheckpoint(file, sim, *scene.params);
  EXPECT_FALSE(fs::exists(file + ".tmp"));

  const CheckpointInfo info = readCheckpointInfo(file);
  EXPECT_EQ(info.dimension, 2);
  EXPECT_EQ(info.particles, sim.particles().size());
  EXPECT_EQ(info.step, 5);
  EXPECT_EQ(info.time, sim.time());

  Simulation<2> loaded(*scene.params);
  readCheckpoint(file, loaded);
  EXPECT_EQ(loaded.stepCount(), sim.stepCount());
  EXPECT_EQ(loaded.time(), sim.time());  // bit for bit
  const auto &a = sim.particles(), &b = loaded.particles();
  EXPECT_TRUE(identical(a.x, b.x));
  EXPECT_TRUE(identical(a.v, b.v));
  EXPECT_TRUE(identical(a.mass, b.mass));
  EXPECT_TRUE(identical(a.rho, b.rho));
  EXPECT_TRUE(identical(a.p, b.p));
  EXPECT_TRUE(identical(a.kind, b.kind));
  EXPECT_TRUE(identical(a.body, b.body));
  EXPECT_TRUE(identical(a.gid, b.gid));

  // A later checkpoint replaces the earlier one.
  sim.step();
  writeCheckpoint(file, sim, *scene.params);
  EXPECT_EQ(readCheckpointInfo(file).step, 6);
}

TEST_F(Checkpoint, RestartedRunMatchesTheUninterruptedRun) {
  checkRestartMatches(smallDamBreak());
}

// Preconditioner Reuse = 4: the set-ups follow the step count (steps 0, 4, ..., 20, ...), so the run
// resumed at step 20 sets up where the uninterrupted one does and applies the same preconditioners.
TEST_F(Checkpoint, RestartedRunWithPreconditionerReuseMatchesTheUninterruptedRun) {
  checkRestartMatches(smallDamBreak("0.0073", {"Linear Solver/Preconditioner Reuse=4"}));
}

// Reuse = 3 and a restart at step 20, between two set-ups (18 and 21): the resumed run sets up at
// step 20 where the uninterrupted one applies step 18's. Both solve every step to the solver's
// relative-residual tolerance, so over the 20 steps after the restart the runs may drift apart by
// about 20 tolerances, not more (measured: 8e-13 with the tolerance 1e-8).
TEST_F(Checkpoint, RestartedRunBetweenPreconditionerSetUpsDiffersOnlyByTheSolverTolerance) {
  const auto scene = smallDamBreak("0.0073", {"Linear Solver/Preconditioner Reuse=3"});
  const double tolerance =
      scene.params->sublist("Linear Solver").sublist("Solver Parameters").get<double>("Convergence Tolerance");
  checkRestartMatches(scene, 20 * tolerance);
}

// Settling: the checkpoint is written at t < 0 (step 20 of 2.5e-4 s from t = -0.0075) and the
// resumed run crosses t = 0 (step 30) as the uninterrupted one does.
TEST_F(Checkpoint, RestartedRunMatchesTheUninterruptedRunAcrossTheEndOfSettling) {
  checkRestartMatches(smallDamBreak("0.0073", {"Time Stepping/Mode=Fixed", "Time Stepping/Time Step=2.5e-4",
                                               "Time Stepping/Settling Time=0.0075"}));
}

// A scene with a rigid body: its pose, velocity and spin come back from /bodies and the resumed
// run moves it as the uninterrupted one does (the Greenhow & Lin entry at D / dx = 11, 40 steps).
TEST_F(Checkpoint, RestartedRunWithABodyMatchesTheUninterruptedRun) {
  checkRestartMatches(loadScene(example("greenhow_lin"),
                                {"Geometry/Particle Spacing=0.01", "Time Stepping/Maximum Steps=40"}));
}

// 3D: a sphere entering a tank and spinning about a tilted axis (its quaternion and 3-vector spin
// come back from /bodies). Its Ifpack2 Chebyshev preconditioner starts its power iteration from a
// random vector, so two runs of this scene differ by less than the solver tolerance (8e-11 after
// 10 steps, Simulation.OneAndTwoThreadsGiveTheSameSteps) even without a restart: the bound is 20
// tolerances, as for a restart between preconditioner set-ups.
TEST_F(Checkpoint, RestartedRunInThreeDimensionsMatchesTheUninterruptedRun) {
  const auto scene = loadScene(std::string(PLUNGE_SOURCE_DIR) + "/test/data/sphere_drop3d.xml",
                               {"Time Stepping/Maximum Steps=40"});
  const double tolerance =
      scene.params->sublist("Linear Solver").sublist("Solver Parameters").get<double>("Convergence Tolerance");
  checkRestartMatches<3>(scene, 20 * tolerance);
}

TEST_F(Checkpoint, RefusesACheckpointWithoutTheScenesBodies) {
  const auto scene = loadScene(example("greenhow_lin"), {"Geometry/Particle Spacing=0.01"});
  Simulation<2> sim(*scene.params);
  const std::string file = path("checkpoint.h5");
  writeCheckpoint(file, sim, *scene.params);
  {  // The same file without its /bodies group (as a body-free scene of this size would write it).
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "bodies", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  Simulation<2> loaded(*scene.params);
  try {
    readCheckpoint(file, loaded);
    FAIL() << "a checkpoint without the body state was accepted";
  } catch (const std::runtime_error& e) {
    expectMentions(e.what(), {file, "/bodies", "1 bodies"});
  }
}

template <int Dim>
void Checkpoint::checkRestartMatches(const SceneInput& scene, double tolerance) {
  Simulation<Dim> whole(*scene.params);
  while (!whole.finished()) whole.step();
  ASSERT_EQ(whole.stepCount(), 40);

  const std::string file = path("checkpoint.h5");
  {
    Simulation<Dim> first(*scene.params);
    for (int i = 0; i < 20; ++i) first.step();
    writeCheckpoint(file, first, *scene.params);
  }
  Simulation<Dim> resumed(*scene.params);
  readCheckpoint(file, resumed);
  ASSERT_EQ(resumed.stepCount(), 20);
  const double settling = scene.params->sublist("Time Stepping").get<double>("Settling Time");
  EXPECT_EQ(resumed.settling(), settling > 0.0);  // the settling case is written at t < 0 ...
  while (!resumed.finished()) resumed.step();  // Maximum Steps counts from step 0: 20 more
  ASSERT_EQ(resumed.stepCount(), 40);
  EXPECT_EQ(resumed.time(), whole.time());
  EXPECT_FALSE(resumed.settling());  // ... and crosses t = 0 after the restart

  const auto &a = whole.particles(), &b = resumed.particles();
  ASSERT_TRUE(identical(a.gid, b.gid));  // same particles in the same order
  const double dx = relativeDifference(a.x, b.x), dv = relativeDifference(a.v, b.v),
               dp = relativeDifference(a.p, b.p);
  std::cout << "restart vs uninterrupted, " << a.size() << " particles at step 40: max |difference| / max |field| = "
            << dx << " (x), " << dv << " (v), " << dp << " (p)\n";
  EXPECT_LE(dx, tolerance);
  EXPECT_LE(dv, tolerance);
  EXPECT_LE(dp, tolerance);
  ASSERT_EQ(whole.bodies().size(), resumed.bodies().size());
  for (std::size_t i = 0; i < whole.bodies().size(); ++i) {
    const auto &p = whole.bodies()[i], &q = resumed.bodies()[i];
    const double bodyTolerance = std::max(tolerance, 1e-12);
    double travelled = 0.0;
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(p.X[d], q.X[d], bodyTolerance * (1.0 + std::abs(p.X[d])));
      EXPECT_NEAR(p.V[d], q.V[d], bodyTolerance * (1.0 + std::abs(p.V[d])));
      EXPECT_NEAR(p.Omega[d], q.Omega[d], bodyTolerance * (1.0 + std::abs(p.Omega[d])));
      if (d < Dim) travelled += std::pow(p.X[d] - p.spec.centre[d], 2);
    }
    EXPECT_NEAR(p.q.w, q.q.w, bodyTolerance);
    EXPECT_NEAR(p.q.x, q.q.x, bodyTolerance);
    EXPECT_NEAR(p.q.y, q.q.y, bodyTolerance);
    EXPECT_NEAR(p.q.z, q.q.z, bodyTolerance);
    EXPECT_GT(std::sqrt(travelled), 0.01);  // it did move
  }
}

TEST_F(Checkpoint, RefusesAnotherParticleCount) {
  const auto scene = smallDamBreak();
  Simulation<2> sim(*scene.params);
  sim.step();
  const std::string file = path("checkpoint.h5");
  writeCheckpoint(file, sim, *scene.params);

  const auto coarser = smallDamBreak("0.0146");
  Simulation<2> other(*coarser.params);
  ASSERT_NE(other.particles().size(), sim.particles().size());
  try {
    readCheckpoint(file, other);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    expectMentions(e.what(), {file, std::to_string(sim.particles().size()) + " particles",
                              "scene produced " + std::to_string(other.particles().size())});
  }
  EXPECT_EQ(other.stepCount(), 0);  // untouched
}

TEST_F(Checkpoint, RefusesAnotherDimension) {
  // A 4 x 4 x 4 block of water: the smallest 3D scene.
  const std::string scene3 = path("cube.xml");
  std::ofstream(scene3) << R"xml(<ParameterList name="Scene">
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="3"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.3, 0.3, 0.3}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Gravity" type="Array(double)" value="{0.0, 0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.05"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.2, 0.2, 0.2}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force"/>
  </ParameterList>
</ParameterList>
)xml";
  const auto cube = loadScene(scene3);
  ASSERT_EQ(cube.dimension, 3);
  Simulation<3> sim3(*cube.params);
  const std::string file = path("checkpoint3d.h5");
  writeCheckpoint(file, sim3, *cube.params);
  EXPECT_EQ(readCheckpointInfo(file).dimension, 3);

  const auto scene = smallDamBreak();
  Simulation<2> sim2(*scene.params);
  try {
    readCheckpoint(file, sim2);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    expectMentions(e.what(), {file, "3D checkpoint", "scene is 2D"});
  }
}

TEST_F(Checkpoint, RefusesMissingAndForeignFiles) {
  const auto scene = smallDamBreak();
  Simulation<2> sim(*scene.params);
  const std::string missing = path("missing.h5"), text = path("notes.h5");
  std::ofstream(text) << "not HDF5\n";
  for (const auto& [file, what] : {std::pair{missing, "no such checkpoint file"},
                                  std::pair{text, "opening the file as HDF5 failed"}}) {
    try {
      readCheckpoint(file, sim);
      ADD_FAILURE() << "expected an error for " << file;
    } catch (const std::runtime_error& e) {
      expectMentions(e.what(), {file, what});
    }
  }
}
