// Truth and belief apart: what the planner, the landing aim, the controller
// and the detector are given does not depend on the simulated world, and the
// harness still fails a plan made for the wrong world.
#include "trials/belief.h"

#include <cmath>
#include <optional>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/perturbation.h"
#include "sim/track_and_judge.h"
#include "test/test_models.h"
#include "trials/believed_world.h"
#include "trials/camera_locator.h"
#include "trials/flip_trial.h"
#include "trials/realism.h"
#include "trials/trial_record.h"
#include "trials/translate_trial.h"

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

// Table I, row 8.
const Eigen::Vector3d kBurger(0.73, -0.18, 0.072);

TEST(BeliefTest, TheBelievedModelTakesTheBeliefAndResolvesTheRest) {
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_NE(model, nullptr) << error;
  Belief belief;
  belief.blade_friction = 0.3;
  belief.burger_thickness_m = 0.012;
  belief.grill_height_m = 0.074;
  sim::KitchenLayout layout;
  Belief resolved;
  ASSERT_TRUE(MakeBelievedModel(model.get(), "kitchen.xml", belief, &layout, &resolved, &error)) << error;
  EXPECT_DOUBLE_EQ(resolved.blade_friction, 0.3);
  EXPECT_DOUBLE_EQ(resolved.burger_thickness_m, 0.012);
  EXPECT_NEAR(resolved.grill_height_m, 0.074, 1e-12);
  EXPECT_NEAR(layout.grill_height_m, 0.074, 1e-12);
  // The rest is the model's own.
  const sim::BurgerSpec nominal = sim::BurgerFromModel(sim::LoadModelFromFile(test::KitchenModelPath(), &error).get());
  EXPECT_DOUBLE_EQ(resolved.burger_mass_kg, nominal.mass_kg);
  EXPECT_DOUBLE_EQ(resolved.burger_diameter_m, nominal.diameter_m);
  EXPECT_FALSE(std::isnan(resolved.grill_friction));

  belief.blade_friction = 7;
  EXPECT_FALSE(MakeBelievedModel(model.get(), "kitchen.xml", belief, &layout, &resolved, &error));
  EXPECT_EQ(error, "belief: blade_friction = 7 is out of range [0.05, 2]");
}

// The planner, the landing aim and the controller get no true value: two
// trials whose true worlds are wildly apart (a blade of ice against one of
// rubber, a patty of 40 g against one of 400 g, a grill 4 mm off, the arm as
// built 20 % heavier or lighter, a servo of 2 ms against one of 8 ms, both
// told 5 ms, a dim warm lamp against a bright cool one and a pale patty
// against a dark one) but whose belief is the same plan the very same
// motion; the simulated worlds, told apart by what the burger did, are not
// the same.
TEST(BeliefTest, AWildlyWrongTruthDoesNotChangeThePlan) {
  auto trial = [](double blade_friction, double grill_friction, double mass_kg, double grill_offset_m, double link_scale,
                  int delay_steps) {
    const bool first = link_scale < 1;
    FlipTrialOptions options;
    options.burger_p_W = kBurger + Eigen::Vector3d(0, 0, grill_offset_m);
    options.belief.grill_height_m = kBurger.z();
    options.belief.blade_friction = 0.35;
    options.belief.control_delay_steps = 5;
    options.tracker.sensing.control_delay_steps = delay_steps;
    options.perturbation.grill_height_offset_m = grill_offset_m;
    options.perturbation.blade_friction = blade_friction;
    options.perturbation.grill_friction = grill_friction;
    options.perturbation.burger_mass_kg = mass_kg;
    options.perturbation.link_mass_scale.fill(link_scale);
    sim::SceneLook& look = options.perturbation.look;
    look.light_scale = first ? 0.7 : 1.3;
    look.light_temperature_k = first ? 2700 : 6500;
    look.light_dir_W = first ? Eigen::Vector3d(0.5, 0, -std::sqrt(0.75)) : Eigen::Vector3d(0, 0, -1);
    look.raw_shade = look.seared_shade = first ? 0.0 : 1.0;
    return RunFlipTrial(test::KitchenModelPath(), options);
  };
  const FlipTrialResult a = trial(0.05, 1.5, 0.04, -0.004, 0.8, 2);
  const FlipTrialResult b = trial(2.0, 0.1, 0.40, 0.004, 1.2, 8);
  ASSERT_EQ(a.status, FlipTrialResult::Status::kOk) << a.message;
  ASSERT_EQ(b.status, FlipTrialResult::Status::kOk) << b.message;
  // The same belief, resolved.
  EXPECT_EQ(BeliefToJson(a.belief), BeliefToJson(b.belief));
  EXPECT_DOUBLE_EQ(a.belief.blade_friction, 0.35);
  EXPECT_EQ(a.belief.control_delay_steps, 5);
  // The same plan: every segment's solve, duration and iterations, the same
  // landing aim (its forward model runs in the believed world), the same
  // trajectory the controller was given.
  ASSERT_EQ(a.planning.size(), b.planning.size());
  for (size_t k = 0; k < a.planning.size(); ++k) {
    EXPECT_EQ(a.planning[k].name, b.planning[k].name);
    EXPECT_EQ(a.planning[k].iterations, b.planning[k].iterations) << a.planning[k].name;
    EXPECT_EQ(a.planning[k].duration_s, b.planning[k].duration_s) << a.planning[k].name;
  }
  EXPECT_EQ(a.landing_aim.aim_offset_W, b.landing_aim.aim_offset_W);
  EXPECT_EQ(a.landing_aim.predicted_miss_W, b.landing_aim.predicted_miss_W);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  ASSERT_FALSE(a.tracking.records.empty());
  ASSERT_FALSE(b.tracking.records.empty());
  ASSERT_EQ(a.tracking.records.size(), b.tracking.records.size());
  for (size_t k = 0; k < a.tracking.records.size(); k += 25) {
    EXPECT_EQ(a.tracking.records[k].q_desired, b.tracking.records[k].q_desired) << "record " << k;
  }
  // ...and two different worlds under it.
  EXPECT_NE(a.scoop.p_SB, b.scoop.p_SB);
}

// What the controllers are given of the servo: the forward model's runs
// behind the latency the robot is told and compensates it, the cell's
// compensates it behind the servo's true delay; the true delay changes
// neither what the forward model runs nor what either law is told.
TEST(BeliefTest, TheTrueServoDelayReachesNoController) {
  std::string error;
  sim::ModelPtr nominal = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_NE(nominal, nullptr) << error;
  Belief belief;
  belief.control_delay_steps = 5;
  std::optional<BelievedWorld> worlds[2];
  for (int k = 0; k < 2; ++k) {
    sim::TrackerOptions tracker;
    tracker.sensing.control_delay_steps = k == 0 ? 2 : 8;
    tracker.sensing.encoder_noise_rad = k == 0 ? 1e-5 : 5e-5;
    tracker.sensing.velocity_from_encoder = true;
    tracker.compensated_delay_steps = 7;  // overruled by the belief
    worlds[k] = MakeBelievedWorld(nominal.get(), "kitchen.xml", belief, kBurger.z(), tracker, &error);
    ASSERT_TRUE(worlds[k].has_value()) << error;
    const sim::TrackerOptions cell = CellController(tracker, worlds[k]->belief);
    EXPECT_EQ(cell.compensated_delay_steps, 5);
    EXPECT_EQ(cell.sensing.control_delay_steps, tracker.sensing.control_delay_steps);  // the servo stays the truth
  }
  for (const std::optional<BelievedWorld>& w : worlds) {
    const sim::TrackerOptions& f = w->forward_tracker;
    EXPECT_EQ(f.sensing.control_delay_steps, 5);
    EXPECT_EQ(f.compensated_delay_steps, 5);
    EXPECT_EQ(f.sensing.encoder_noise_rad, 0.0);
    EXPECT_FALSE(f.sensing.velocity_from_encoder);
  }
  // Unset, the robot is told no latency.
  EXPECT_EQ(CellController(sim::TrackerOptions{}, Belief{}).compensated_delay_steps, 0);
  belief.control_delay_steps = 11;
  EXPECT_FALSE(belief.IsValid(&error));
  EXPECT_EQ(error, "belief: control_delay_steps = 11 is out of range [0, 10]");
}

// The told latency does reach the landing aim: its forward model, run
// behind 8 ms instead of 2, predicts another landing (so that the equal
// aims of two trials told the same are no accident of a model blind to it).
TEST(BeliefTest, TheToldServoLatencyReachesTheLandingAim) {
  auto aim = [](int told) {
    FlipTrialOptions options;
    options.burger_p_W = kBurger;
    options.belief.control_delay_steps = told;
    options.tracker.sensing.control_delay_steps = 5;
    return RunFlipTrial(test::KitchenModelPath(), options);
  };
  const FlipTrialResult a = aim(2), b = aim(8);
  ASSERT_EQ(a.status, FlipTrialResult::Status::kOk) << a.message;
  ASSERT_EQ(b.status, FlipTrialResult::Status::kOk) << b.message;
  ASSERT_TRUE(a.landing_aim.ran && b.landing_aim.ran);
  EXPECT_NE(a.landing_aim.predicted_miss_W.front(), b.landing_aim.predicted_miss_W.front());
  EXPECT_EQ(TrialResultToJson(b)["belief"]["control_delay_steps"], 8);
}

// A flip planned for a burger 6 cm from where it lies (a detector gone
// wrong) misses, in the paper's imperfect cell as in the ideal one: the
// harness can still fail a bad plan.
TEST(BeliefTest, AFlipPlannedForTheWrongLocationFails) {
  FlipTrialOptions options;
  options.burger_p_W = kBurger;
  options.belief.blade_friction = 0.35;
  const RealismDraw draw = DrawRealism(PaperProfile(), 5);
  AddToTruth(draw, &options.perturbation);
  options.tracker.sensing = draw.sensing;
  options.locate_burger = [](const mjModel*, mjData*, const mjModel*, const sim::KitchenLayout&, Eigen::Vector3d* p_b,
                             std::string* message) {
    *p_b = kBurger + Eigen::Vector3d(0.06, 0.0, 0.0);
    *message = "a detector 6 cm off";
    return true;
  };
  const FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  ASSERT_TRUE(r.burger_planned_W.has_value());
  EXPECT_NEAR((*r.burger_planned_W - kBurger).head<2>().norm(), 0.06, 1e-12);
  const nlohmann::json j = TrialResultToJson(r);
  EXPECT_FALSE(j["chain"]["flip"].get<bool>()) << j.dump(2);
  EXPECT_FALSE(j["failed_stage"].is_null());
}

// The robot can see every burger: with the arm at home (parked out of the
// camera's view of the grill) a patty lying where the former home's blade
// hung over the grill, near (0.62, 0.03), is found to within 2 mm; with the
// arm held in that former pose, the blade covers part of it.
TEST(BeliefTest, ABurgerUnderTheFormerHomeBladeIsDetectedFromHome) {
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_NE(model, nullptr) << error;
  sim::KitchenLayout layout;
  ASSERT_TRUE(sim::ResolveKitchenLayout(model.get(), "kitchen.xml", &layout, &error)) << error;
  const Eigen::Vector3d p_b(0.62, 0.03, layout.grill_height_m);
  sim::DataPtr data = sim::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(model.get(), data.get(), layout, p_b, sim::BurgerFromModel(model.get()).thickness_m);
  const BurgerLocator locate = MakeCameraLocator("");
  Eigen::Vector3d found;
  std::string message;
  ASSERT_TRUE(locate(model.get(), data.get(), model.get(), layout, &found, &message)) << message;
  EXPECT_LT((found - p_b).norm(), 0.002) << message;

  const double former_home[] = {0, 0.11, 0.92, 0, -1.03, 0};
  for (int j = 0; j < sim::kNumArmJoints; ++j) data->qpos[layout.qpos_adr[j]] = former_home[j];
  // The blade there covers part of the patty: the detector either finds it
  // from its visible edge, to within a few millimetres, or finds none; it
  // never reports a patty somewhere else.
  if (locate(model.get(), data.get(), model.get(), layout, &found, &message)) {
    EXPECT_LT((found - p_b).head<2>().norm(), 0.005) << message;
  } else {
    EXPECT_THAT(message, HasSubstr("no burger found"));
  }
}

// The detector uses the camera as the robot knows it, never where it truly
// is: the installed calibration refined against the markers as surveyed
// (the believed world's). A camera truly 1 cm off is found from the
// markers; markers whose survey is 1 cm off move the detection with them.
TEST(BeliefTest, TheDetectorDoesNotKnowWhereTheCameraTrulyIs) {
  std::string error;
  sim::ModelPtr truth = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_NE(truth, nullptr) << error;
  sim::ModelPtr believed(mj_copyModel(nullptr, truth.get()));
  sim::KitchenLayout layout;
  ASSERT_TRUE(sim::ResolveKitchenLayout(truth.get(), "kitchen.xml", &layout, &error)) << error;
  sim::WorldPerturbation p;
  p.camera_offset_m = Eigen::Vector3d(0.01, 0, 0);
  ASSERT_TRUE(sim::ApplyWorldPerturbation(truth.get(), layout, p, &error)) << error;
  const Eigen::Vector3d p_b(0.75, -0.15, layout.grill_height_m);
  sim::DataPtr data = sim::MakeData(truth.get());
  mj_resetDataKeyframe(truth.get(), data.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(truth.get(), data.get(), layout, p_b, sim::BurgerFromModel(truth.get()).thickness_m);
  Eigen::Vector3d found;
  std::string message;
  ASSERT_TRUE(MakeCameraLocator("")(truth.get(), data.get(), believed.get(), layout, &found, &message)) << message;
  EXPECT_THAT(message, HasSubstr("self-calibrated against 4 markers"));
  EXPECT_NEAR(found.x() - p_b.x(), 0.0, 0.002) << message;
  EXPECT_NEAR(found.y() - p_b.y(), 0.0, 0.002) << message;
  // Without the markers (camera_markers: false) it keeps its installed
  // calibration: seen by a camera truly +1 cm in x, the patty appears 1 cm
  // further in -x.
  ASSERT_TRUE(MakeCameraLocator("", {}, false)(truth.get(), data.get(), believed.get(), layout, &found, &message))
      << message;
  EXPECT_THAT(message, HasSubstr("the installed calibration"));
  EXPECT_NEAR(found.x() - p_b.x(), -0.01, 0.002) << message;
  EXPECT_NEAR(found.y() - p_b.y(), 0.0, 0.002) << message;
  // Surveyed 1 cm further in +x than they lie, the markers make the camera
  // look 1 cm further on, and the patty appears 1 cm further in +x.
  ASSERT_EQ(SurveyedMarkers(believed.get()).size(), 4u);
  for (int g = 0; g < believed->ngeom; ++g) {
    const char* name = mj_id2name(believed.get(), mjOBJ_GEOM, g);
    if (name != nullptr && std::string(name).rfind("marker_", 0) == 0) believed->geom_pos[3 * g] += 0.01;
  }
  ASSERT_TRUE(MakeCameraLocator("")(truth.get(), data.get(), believed.get(), layout, &found, &message)) << message;
  EXPECT_NEAR(found.x() - p_b.x(), 0.01, 0.002) << message;
  EXPECT_NEAR(found.y() - p_b.y(), 0.0, 0.002) << message;
}

// The detector is told nothing drawn: the same patty seen under a dim warm
// lamp and under a bright cool one, pale and dark, raw and seared side up,
// is found where it lies, with the believed (nominal) world's camera,
// grill and patty only; that world is left as it was.
TEST(BeliefTest, TheDetectorFindsThePattyWhateverTheLightAndColour) {
  std::string error;
  sim::ModelPtr believed = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_NE(believed, nullptr) << error;
  sim::KitchenLayout layout;
  ASSERT_TRUE(sim::ResolveKitchenLayout(believed.get(), "kitchen.xml", &layout, &error)) << error;
  const std::vector<float> believed_rgba(believed->geom_rgba, believed->geom_rgba + 4 * believed->ngeom);
  const std::vector<float> believed_light(believed->light_diffuse, believed->light_diffuse + 3 * believed->nlight);
  int k = 0;
  for (const uint64_t seed : {11u, 12u, 13u, 14u}) {
    const RealismDraw draw = DrawRealism(IndustrialProfile(), seed);
    sim::ModelPtr truth(mj_copyModel(nullptr, believed.get()));
    sim::WorldPerturbation p;
    p.look = draw.world.look;
    ASSERT_TRUE(sim::ApplyWorldPerturbation(truth.get(), layout, p, &error)) << error;
    const Eigen::Vector3d p_b(0.62 + 0.08 * k, -0.35 + 0.15 * k, layout.grill_height_m);
    sim::DataPtr data = sim::MakeData(truth.get());
    mj_resetDataKeyframe(truth.get(), data.get(), layout.home_key_id);
    sim::PlaceBurgerFlat(truth.get(), data.get(), layout, p_b, sim::BurgerFromModel(truth.get()).thickness_m);
    if (k++ % 2 == 1) {
      mjtNum* q = data->qpos + truth->jnt_qposadr[layout.burger_joint_id] + 3;  // seared side up
      q[0] = 0;
      q[1] = 1;
      q[2] = q[3] = 0;
    }
    vision::SensorNoise noise = draw.camera;
    Eigen::Vector3d found;
    std::string message;
    ASSERT_TRUE(MakeCameraLocator("", noise)(truth.get(), data.get(), believed.get(), layout, &found, &message))
        << "seed " << seed << ": " << message << "\n" << RealismToJson(IndustrialProfile(), draw).dump();
    EXPECT_LT((found - p_b).head<2>().norm(), 0.003) << "seed " << seed << ": " << message;
  }
  EXPECT_EQ(believed_rgba, std::vector<float>(believed->geom_rgba, believed->geom_rgba + 4 * believed->ngeom));
  EXPECT_EQ(believed_light, std::vector<float>(believed->light_diffuse, believed->light_diffuse + 3 * believed->nlight));
}

// Under the paper profile too, a fast carry planned without the cone makes
// the burger slip, and one planned with it holds.
TEST(BeliefTest, UnderThePaperProfileAFastCarryWithoutTheConeSlips) {
  auto carry = [](bool cone) {
    TranslateTrialOptions options;
    options.waypoints = {Eigen::Vector3d(0.65, -0.30, 0.122), Eigen::Vector3d(0.80, -0.10, 0.122)};
    options.perturbation.blade_friction = 0.4;
    options.belief.blade_friction = 0.4;
    const RealismDraw draw = DrawRealism(PaperProfile(), 3);
    AddToTruth(draw, &options.perturbation);
    options.tracker.sensing = draw.sensing;
    options.planner.translate_cone = cone;
    if (!cone) {
      options.planner.time_weight = 1e6;  // as fast as the arm allows
      options.friction_safety = 1.0;
    }
    return RunTranslateTrial(test::KitchenModelPath(), options);
  };
  const TranslateTrialResult fast = carry(false);
  ASSERT_EQ(fast.status, FlipTrialResult::Status::kOk) << fast.message;
  ASSERT_EQ(fast.legs.size(), 1u);
  EXPECT_FALSE(fast.legs[0].verdict.success) << fast.legs[0].verdict.message;
  EXPECT_GT(fast.legs[0].verdict.slip_m, fast.legs[0].verdict.max_slip_m) << fast.legs[0].verdict.message;
  const TranslateTrialResult held = carry(true);
  ASSERT_EQ(held.status, FlipTrialResult::Status::kOk) << held.message;
  ASSERT_EQ(held.legs.size(), 1u);
  EXPECT_TRUE(held.legs[0].verdict.success) << held.legs[0].verdict.message;
}

}  // namespace
}  // namespace spatula::trials
