#include "planner/robot_model.h"

#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "test/test_models.h"

namespace spatula::planner {
namespace {

using ::testing::HasSubstr;

// Double-precision agreement between two exact computations of the same
// quantity (RNEA vs MuJoCo's composite algorithms): torques are O(100) N m.
constexpr double kExactTol = 1e-9;
// Central differences with step 1e-6 have truncation ~1e-12 * f''' and
// round-off ~1e-16 / 1e-6 * |f|; 1e-6 covers both for these magnitudes.
constexpr double kFiniteDifferenceTol = 1e-6;
constexpr double kFdStep = 1e-6;
constexpr int kNumRandomStates = 100;

struct ModelCase {
  std::string name;
  std::string xml;   // inline model, or empty for the kitchen file
  std::string site;
};
void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.name; }

class RobotModelTest : public ::testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override {
    const ModelCase& c = GetParam();
    std::string error;
    model_ = c.xml.empty() ? sim::LoadModelFromFile(test::KitchenModelPath(), &error)
                           : sim::LoadModelFromString(c.xml, &error);
    ASSERT_NE(model_, nullptr) << error;
    // mj_inverse must see only eq. (1): no contacts or limits.
    model_->opt.disableflags |= mjDSBL_CONSTRAINT;
    data_ = sim::MakeData(model_.get());
    site_id_ = mj_name2id(model_.get(), mjOBJ_SITE, c.site.c_str());
    ASSERT_GE(site_id_, 0);
    std::optional<RobotModel> robot = RobotModel::FromMjModel(model_.get(), c.site, &error);
    ASSERT_TRUE(robot.has_value()) << error;
    robot_ = *robot;
  }

  // Random state within (or near) the joint ranges, fixed seed per test.
  void Draw(std::mt19937* rng, JointVec<double>* q, JointVec<double>* qd,
            JointVec<double>* qdd) const {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < kNumJoints; ++i) {
      (*q)[i] = 3.0 * unit(*rng);
      (*qd)[i] = 4.0 * unit(*rng);
      (*qdd)[i] = 20.0 * unit(*rng);
    }
  }

  // Writes the arm's state into mjData (other dofs at qpos0, at rest).
  void Load(const JointVec<double>& q, const JointVec<double>& qd,
            const JointVec<double>& qdd) {
    mj_resetData(model_.get(), data_.get());
    for (int i = 0; i < kNumJoints; ++i) {
      data_->qpos[robot_.links()[i].qpos_adr] = q[i];
      data_->qvel[robot_.links()[i].dof_adr] = qd[i];
      data_->qacc[robot_.links()[i].dof_adr] = qdd[i];
    }
  }

  sim::ModelPtr model_;
  sim::DataPtr data_;
  int site_id_ = -1;
  RobotModel robot_;
};

TEST_P(RobotModelTest, SitePoseMatchesMjKinematics) {
  std::mt19937 rng(1);
  for (int k = 0; k < kNumRandomStates; ++k) {
    JointVec<double> q, qd, qdd;
    Draw(&rng, &q, &qd, &qdd);
    Load(q, qd, qdd);
    mj_kinematics(model_.get(), data_.get());
    Vec3<double> p_WS;
    Mat3<double> R_WS;
    robot_.SitePose<double>(q, &p_WS, &R_WS);
    const mjtNum* p = data_->site_xpos + 3 * site_id_;
    const mjtNum* R = data_->site_xmat + 9 * site_id_;
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(p_WS[r], p[r], kExactTol);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(R_WS(r, c), R[3 * r + c], kExactTol);
    }
  }
}

TEST_P(RobotModelTest, SiteJacobianMatchesMjJacSite) {
  std::mt19937 rng(2);
  const int nv = model_->nv;
  std::vector<mjtNum> jacp(3 * nv), jacr(3 * nv);
  for (int k = 0; k < kNumRandomStates; ++k) {
    JointVec<double> q, qd, qdd;
    Draw(&rng, &q, &qd, &qdd);
    Load(q, qd, qdd);
    mj_forward(model_.get(), data_.get());
    mj_jacSite(model_.get(), data_.get(), jacp.data(), jacr.data(), site_id_);
    const Eigen::Matrix<double, 6, kNumJoints> J = robot_.SiteJacobian(q);
    for (int c = 0; c < kNumJoints; ++c) {
      const int dof = robot_.links()[c].dof_adr;
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(J(r, c), jacp[r * nv + dof], kExactTol);
        EXPECT_NEAR(J(3 + r, c), jacr[r * nv + dof], kExactTol);
      }
    }
  }
}

TEST_P(RobotModelTest, InverseDynamicsMatchesMjInverse) {
  std::mt19937 rng(3);
  for (int k = 0; k < kNumRandomStates; ++k) {
    JointVec<double> q, qd, qdd;
    Draw(&rng, &q, &qd, &qdd);
    Load(q, qd, qdd);
    mj_inverse(model_.get(), data_.get());
    const JointVec<double> u = robot_.InverseDynamics<double>(q, qd, qdd);
    for (int i = 0; i < kNumJoints; ++i) {
      EXPECT_NEAR(u[i], data_->qfrc_inverse[robot_.links()[i].dof_adr], kExactTol)
          << "joint " << i << " state " << k;
    }
  }
}

// One forward pass for both: the torques still match mj_inverse, and the site
// motion is the one SiteKinematics gives (which the tests above check
// against MuJoCo); the gravity offset must not leak into the site's a_WS.
TEST_P(RobotModelTest, SharedForwardPassGivesTheSameTorquesAndSiteMotion) {
  std::mt19937 rng(13);
  for (int k = 0; k < kNumRandomStates; ++k) {
    JointVec<double> q, qd, qdd;
    Draw(&rng, &q, &qd, &qdd);
    Load(q, qd, qdd);
    mj_inverse(model_.get(), data_.get());
    SiteMotion<double> site;
    const JointVec<double> u = robot_.InverseDynamicsAndSite<double>(q, qd, qdd, &site);
    for (int i = 0; i < kNumJoints; ++i) {
      EXPECT_NEAR(u[i], data_->qfrc_inverse[robot_.links()[i].dof_adr], kExactTol)
          << "joint " << i << " state " << k;
    }
    const SiteMotion<double> alone = robot_.SiteKinematics<double>(q, qd, qdd);
    EXPECT_LT((site.p_WS - alone.p_WS).norm(), 1e-12);
    EXPECT_LT((site.R_WS - alone.R_WS).norm(), 1e-12);
    EXPECT_LT((site.v_WS - alone.v_WS).norm(), 1e-12);
    EXPECT_LT((site.w_WS - alone.w_WS).norm(), 1e-12);
    EXPECT_LT((site.a_WS - alone.a_WS).norm(), 1e-12);
    EXPECT_LT((site.alpha_WS - alone.alpha_WS).norm(), 1e-12);
  }
}

TEST_P(RobotModelTest, MassMatrixMatchesMjFullM) {
  std::mt19937 rng(4);
  const int nv = model_->nv;
  std::vector<mjtNum> full(nv * nv);
  for (int k = 0; k < kNumRandomStates; ++k) {
    JointVec<double> q, qd, qdd;
    Draw(&rng, &q, &qd, &qdd);
    Load(q, qd, qdd);
    mj_forward(model_.get(), data_.get());
    mj_fullM(model_.get(), full.data(), data_->qM);
    const auto D = robot_.MassMatrix(q);
    for (int r = 0; r < kNumJoints; ++r) {
      for (int c = 0; c < kNumJoints; ++c) {
        EXPECT_NEAR(D(r, c),
                    full[robot_.links()[r].dof_adr * nv + robot_.links()[c].dof_adr],
                    kExactTol);
      }
    }
  }
}

TEST_P(RobotModelTest, SiteAccelerationIsTimeDerivativeOfVelocity) {
  // Along q(t) = q + t qd + t^2/2 qdd, the site velocity's derivative at t = 0
  // must equal a = J qdd + Jdot qd (and likewise the angular acceleration).
  std::mt19937 rng(5);
  for (int k = 0; k < kNumRandomStates; ++k) {
    JointVec<double> q, qd, qdd;
    Draw(&rng, &q, &qd, &qdd);
    auto motion_at = [&](double t) {
      return robot_.SiteKinematics<double>(q + t * qd + 0.5 * t * t * qdd, qd + t * qdd, qdd);
    };
    const SiteMotion<double> s = robot_.SiteKinematics<double>(q, qd, qdd);
    const SiteMotion<double> plus = motion_at(kFdStep), minus = motion_at(-kFdStep);
    const Eigen::Vector3d a_fd = (plus.v_WS - minus.v_WS) / (2 * kFdStep);
    const Eigen::Vector3d alpha_fd = (plus.w_WS - minus.w_WS) / (2 * kFdStep);
    const Eigen::Vector3d v_fd = (plus.p_WS - minus.p_WS) / (2 * kFdStep);
    EXPECT_LT((s.a_WS - a_fd).norm(), kFiniteDifferenceTol * (1 + s.a_WS.norm()));
    EXPECT_LT((s.alpha_WS - alpha_fd).norm(), kFiniteDifferenceTol * (1 + s.alpha_WS.norm()));
    EXPECT_LT((s.v_WS - v_fd).norm(), kFiniteDifferenceTol * (1 + s.v_WS.norm()));
  }
}

TEST_P(RobotModelTest, AutoDiffDerivativesMatchCentralDifferences) {
  std::mt19937 rng(6);
  for (int k = 0; k < 20; ++k) {
    JointVec<double> q, qd, qdd;
    Draw(&rng, &q, &qd, &qdd);
    // Seed the 18 directions (q, qd, qdd).
    JointVec<NodeAutoDiff> qa, qda, qdda;
    for (int i = 0; i < kNumJoints; ++i) {
      qa[i] = NodeAutoDiff(q[i], 3 * kNumJoints, i);
      qda[i] = NodeAutoDiff(qd[i], 3 * kNumJoints, kNumJoints + i);
      qdda[i] = NodeAutoDiff(qdd[i], 3 * kNumJoints, 2 * kNumJoints + i);
    }
    const JointVec<NodeAutoDiff> u = robot_.InverseDynamics<NodeAutoDiff>(qa, qda, qdda);
    const SiteMotion<NodeAutoDiff> s = robot_.SiteKinematics<NodeAutoDiff>(qa, qda, qdda);
    for (int dir = 0; dir < 3 * kNumJoints; ++dir) {
      JointVec<double> dq = JointVec<double>::Zero(), dqd = dq, dqdd = dq;
      (dir < 6 ? dq : dir < 12 ? dqd : dqdd)[dir % 6] = kFdStep;
      const JointVec<double> up = robot_.InverseDynamics<double>(q + dq, qd + dqd, qdd + dqdd);
      const JointVec<double> um = robot_.InverseDynamics<double>(q - dq, qd - dqd, qdd - dqdd);
      const SiteMotion<double> sp = robot_.SiteKinematics<double>(q + dq, qd + dqd, qdd + dqdd);
      const SiteMotion<double> sm = robot_.SiteKinematics<double>(q - dq, qd - dqd, qdd - dqdd);
      for (int i = 0; i < kNumJoints; ++i) {
        const double fd = (up[i] - um[i]) / (2 * kFdStep);
        EXPECT_NEAR(u[i].derivatives()[dir], fd, kFiniteDifferenceTol * (1 + std::abs(fd)))
            << "du" << i << "/dx" << dir;
      }
      for (int r = 0; r < 3; ++r) {
        const double fd_a = (sp.a_WS[r] - sm.a_WS[r]) / (2 * kFdStep);
        const double fd_p = (sp.p_WS[r] - sm.p_WS[r]) / (2 * kFdStep);
        EXPECT_NEAR(s.a_WS[r].derivatives()[dir], fd_a, kFiniteDifferenceTol * (1 + std::abs(fd_a)));
        EXPECT_NEAR(s.p_WS[r].derivatives()[dir], fd_p, kFiniteDifferenceTol * (1 + std::abs(fd_p)));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Models, RobotModelTest,
    ::testing::Values(ModelCase{"TestArm", test::kTestArmXml, "tip"},
                      ModelCase{"Kitchen", "", sim::kSpatulaSiteName}),
    [](const ::testing::TestParamInfo<ModelCase>& info) { return info.param.name; });

TEST(RobotModelBuildTest, EulerAnglesRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int k = 0; k < 100; ++k) {
    const Vec3<double> o(angle(rng), angle(rng), angle(rng));
    const Vec3<double> back = EulerZYXFromRotation<double>(RotationFromEulerZYX<double>(o));
    EXPECT_LT((back - o).norm(), 1e-12);
  }
  // R = Rz Ry Rx: a positive pitch o_y turns the blade's x axis (its tip) down.
  const Mat3<double> R = RotationFromEulerZYX<double>(Vec3<double>(0, 0.314, 0));
  EXPECT_LT(R(2, 0), 0);
}

TEST(RobotModelBuildTest, RejectsMissingSite) {
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromString(test::kTestArmXml, &error);
  ASSERT_NE(model, nullptr) << error;
  EXPECT_FALSE(RobotModel::FromMjModel(model.get(), "no_such_site", &error).has_value());
  EXPECT_THAT(error, HasSubstr("no site 'no_such_site'"));
}

TEST(RobotModelBuildTest, RejectsTooFewJoints) {
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromString(R"(
    <mujoco><worldbody><body name="a"><joint name="j" axis="0 0 1"/>
      <geom type="sphere" size="0.1"/><site name="s"/></body></worldbody></mujoco>)",
                                                 &error);
  ASSERT_NE(model, nullptr) << error;
  EXPECT_FALSE(RobotModel::FromMjModel(model.get(), "s", &error).has_value());
  EXPECT_THAT(error, HasSubstr("found 1 hinge joints"));
}

TEST(RobotModelBuildTest, RejectsBodyBranchingOffTheArm) {
  std::string xml = test::kTestArmXml;
  // A second body on link 3 would be invisible to a serial-chain RNEA.
  const std::string anchor = "<body name=\"l4\"";
  xml.insert(xml.find(anchor),
             "<body name=\"extra\"><geom type=\"sphere\" size=\"0.02\" mass=\"1\"/></body>\n");
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromString(xml, &error);
  ASSERT_NE(model, nullptr) << error;
  EXPECT_FALSE(RobotModel::FromMjModel(model.get(), "tip", &error).has_value());
  EXPECT_THAT(error, HasSubstr("body 'extra' branches off the arm at 'l3'"));
}

}  // namespace
}  // namespace spatula::planner
