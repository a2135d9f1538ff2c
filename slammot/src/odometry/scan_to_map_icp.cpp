#include "slammot/odometry/scan_to_map_icp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "slammot/core/se3.hpp"

namespace slammot {
namespace {

struct NormalEquations {
  Matrix6d H = Matrix6d::Zero();
  Vector6d b = Vector6d::Zero();
  double weighted_sq_sum = 0.0;
  double dof = 0.0;  // residual dimensions: 1 per plane term, 3 per point term
  int count = 0;
};

// Partial sums over a range of source points. Point-to-point terms, J = [I, -P] (P = [p]x):
// J^T J = [I, -P; P, P^T P], J^T r = [r; p x r], accumulated as sums so J is never formed.
struct Accumulator {
  NormalEquations ne;
  double w_sum = 0.0;
  Eigen::Vector3d wp_sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d wPP = Eigen::Matrix3d::Zero();  // sum w P^T P = sum w (|p|^2 I - p p^T)
  Eigen::Vector3d wr_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d wpxr_sum = Eigen::Vector3d::Zero();

  void join(const Accumulator& o) {
    ne.H += o.ne.H;
    ne.b += o.ne.b;
    ne.weighted_sq_sum += o.ne.weighted_sq_sum;
    ne.dof += o.ne.dof;
    ne.count += o.ne.count;
    w_sum += o.w_sum;
    wp_sum += o.wp_sum;
    wPP += o.wPP;
    wr_sum += o.wr_sum;
    wpxr_sum += o.wpxr_sum;
  }

  // Point-to-plane: r = n^T (p - c), J = [n^T, (p x n)^T].
  void addPlane(const Eigen::Vector3d& p, const Eigen::Vector3f& pf, const VoxelPlane& plane,
                double kappa_sq) {
    const Eigen::Vector3d n = plane.normal.cast<double>();
    const double r = n.dot(pf.cast<double>() - plane.centroid.cast<double>());
    const double w = std::pow(kappa_sq / (kappa_sq + r * r), 2);
    Vector6d J;
    J << n, p.cross(n);
    ne.H.noalias() += (w * J) * J.transpose();
    ne.b.noalias() += (w * r) * J;
    ne.weighted_sq_sum += w * r * r;
    ne.dof += 1.0;
  }

  void addPoint(const Eigen::Vector3d& p, const Eigen::Vector3f& pf, const MapNeighbor& nb,
                double kappa_sq) {
    const double w = std::pow(kappa_sq / (kappa_sq + nb.squared_distance), 2);
    const Eigen::Vector3d r = (pf - nb.point).cast<double>();
    w_sum += w;
    wp_sum += w * p;
    wPP.noalias() += w * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
    wr_sum += w * r;
    wpxr_sum += w * p.cross(r);
    ne.weighted_sq_sum += w * static_cast<double>(nb.squared_distance);
    ne.dof += 3.0;
  }

  // The point terms' sums into H and b.
  NormalEquations finish() const {
    NormalEquations out = ne;
    const Eigen::Matrix3d P = hat(wp_sum);  // sum w P (P is linear in p)
    out.H.topLeftCorner<3, 3>() += w_sum * Eigen::Matrix3d::Identity();
    out.H.topRightCorner<3, 3>() -= P;
    out.H.bottomLeftCorner<3, 3>() += P;
    out.H.bottomRightCorner<3, 3>() += wPP;
    out.b.head<3>() += wr_sum;
    out.b.tail<3>() += wpxr_sum;
    return out;
  }
};

// The map's answer for a transformed point: a planar voxel under the point itself answers with
// one probe; otherwise the nearest stored point in the neighbourhood (false: none usable).
bool correspondence(const VoxelHashMap& map, const Eigen::Vector3f& pf, float tau, bool use_planes,
                    MapNeighbor& nb) {
  const VoxelPlane* own = use_planes ? map.planeAt(pf) : nullptr;
  if (own != nullptr && own->planar() && std::abs(own->normal.dot(pf - own->centroid)) < tau) {
    nb.plane = own;
    return true;
  }
  if (!map.nearest(pf, tau, &nb)) return false;
  return !(use_planes &&
           (nb.plane->shape == VoxelShape::kLinear || nb.plane->shape == VoxelShape::kUnknown));
}

// One linearisation at T: correspondences, weights, and the normal equations, with rotations
// about the sensor position c (lever arms p - c), so that the rotation and translation blocks stay
// decoupled however far the sensor is from the world origin. Parallel over the source points with
// a deterministic reduction (fixed chunks, fixed join order): same input, same bits.
NormalEquations linearise(const std::vector<Eigen::Vector3f>& source, const VoxelHashMap& map,
                          const Eigen::Isometry3d& T, float tau, double kappa_sq, bool use_planes) {
  const Eigen::Vector3d c = T.translation();
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  auto body = [&](const tbb::blocked_range<std::size_t>& range, Accumulator acc) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Eigen::Vector3f pf = R * source[i] + t;
      MapNeighbor nb;
      if (!correspondence(map, pf, tau, use_planes, nb)) continue;
      const Eigen::Vector3d p = pf.cast<double>() - c;
      ++acc.ne.count;
      if (use_planes && nb.plane->planar())
        acc.addPlane(p, pf, *nb.plane, kappa_sq);
      else
        acc.addPoint(p, pf, nb, kappa_sq);
    }
    return acc;
  };
  constexpr std::size_t kGrain = 256;
  const Accumulator acc = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, source.size(), kGrain), Accumulator{}, body,
      [](Accumulator a, const Accumulator& b) {
        a.join(b);
        return a;
      });
  return acc.finish();
}

// Left update about c: T <- Tr(c) exp(delta) Tr(-c) T.
Eigen::Isometry3d applyAbout(const Eigen::Vector3d& c, const Vector6d& delta,
                             const Eigen::Isometry3d& T) {
  return Eigen::Translation3d(c) * expSE3(delta) * Eigen::Translation3d(-c) * T;
}

// Constant-velocity prior (CT-ICP's idea of regularising scan-to-map ICP by the motion model):
// r = log(Tr(-c) T T_prior^-1 Tr(c)) ~ delta + r0 in the update's tangent, with information
// weight * N * diag(1, 1, 1, L^2, L^2, L^2) (N correspondences, L the lever arm): a direction
// that fewer than about weight * N correspondences constrain (a straight corridor along its
// axis) follows the prediction instead of sliding.
void addMotionPrior(const Eigen::Isometry3d& T, const Eigen::Isometry3d& T_prior,
                    const IcpOptions& o, NormalEquations* ne) {
  if (o.motion_prior_weight <= 0.0) return;
  const Eigen::Vector3d c = T.translation();
  const Vector6d r0 =
      logSE3(Eigen::Translation3d(-c) * T * T_prior.inverse() * Eigen::Translation3d(c));
  if (!r0.allFinite()) return;
  const double info = o.motion_prior_weight * ne->count;
  const double lever_sq = o.motion_prior_lever_m * o.motion_prior_lever_m;
  Vector6d lambda;
  lambda << Eigen::Vector3d::Constant(info), Eigen::Vector3d::Constant(info * lever_sq);
  ne->H.diagonal() += lambda;
  ne->b += lambda.cwiseProduct(r0);
}

}  // namespace

Matrix6d adjointSE3(const Eigen::Isometry3d& T) {
  Matrix6d ad = Matrix6d::Zero();
  const Eigen::Matrix3d R = T.linear();
  ad.topLeftCorner<3, 3>() = R;
  ad.topRightCorner<3, 3>() = hat(T.translation()) * R;
  ad.bottomRightCorner<3, 3>() = R;
  return ad;
}

namespace {

/// Covariance of the solution T in the ego tangent, from the last linearisation (about centre c);
/// zero when H is singular or the result is not finite.
Matrix6d egoCovariance(const NormalEquations& ne, const Eigen::Vector3d& c,
                       const Eigen::Isometry3d& T) {
  Matrix6d covariance_ego = Matrix6d::Zero();
  // Weighted residual variance per residual dimension (6 parameters).
  const double dof = std::max(1.0, ne.dof - 6.0);
  const double s2 = ne.weighted_sq_sum / dof;
  const Eigen::FullPivLU<Matrix6d> lu(ne.H);
  if (lu.isInvertible()) {
    // The last step's tangent is the left one of Tr(-c) T; the ego covariance is its right one.
    const Matrix6d ad_inv = adjointSE3((Eigen::Translation3d(-c) * T).inverse());
    const Matrix6d cov_left = s2 * lu.inverse();
    Matrix6d cov = ad_inv * cov_left * ad_inv.transpose();
    covariance_ego = 0.5 * (cov + cov.transpose());
  }
  if (!covariance_ego.allFinite()) covariance_ego.setZero();
  return covariance_ego;
}

}  // namespace

IcpResult alignScanToMap(const std::vector<Eigen::Vector3f>& source_ego, const VoxelHashMap& map,
                         const Eigen::Isometry3d& T_world_ego_init, const IcpOptions& options,
                         const Eigen::Isometry3d* T_world_ego_prior) {
  IcpResult result;
  result.T_world_ego = T_world_ego_init;
  if (map.empty() || source_ego.empty() || !T_world_ego_init.matrix().allFinite()) return result;
  Eigen::Isometry3d T = T_world_ego_init;
  NormalEquations ne;
  Eigen::Vector3d c = T.translation();  // centre of the last linearisation
  const bool refine = options.fine_kernel_m > 0.0 && options.fine_kernel_m < options.kernel_m;
  for (int stage = 0; stage < (refine ? 2 : 1); ++stage) {
    const float tau = static_cast<float>(
        stage == 0 ? options.max_correspondence_m
                   : std::min(options.max_correspondence_m, options.fine_max_correspondence_m));
    const double kappa = stage == 0 ? options.kernel_m : options.fine_kernel_m;
    const double kappa_sq = kappa * kappa;
    result.status = IcpStatus::kMaxIterations;
    // Correspondences flipping between voxels can leave a limit cycle just above the tolerance;
    // steps that stop shrinking while within 10x of it count as converged.
    double best_step = std::numeric_limits<double>::infinity();
    int stalled = 0;
    for (int it = 0; it < options.max_iterations; ++it) {
      ne = linearise(source_ego, map, T, tau, kappa_sq, options.point_to_plane);
      ++result.iterations;
      result.inliers = ne.count;
      if (ne.count < std::max(options.min_correspondences, 6)) {
        result.status = IcpStatus::kTooFewCorrespondences;
        break;
      }
      c = T.translation();
      addMotionPrior(T, T_world_ego_prior ? *T_world_ego_prior : T_world_ego_init, options, &ne);
      const Eigen::LDLT<Matrix6d> ldlt(ne.H);
      const Vector6d delta = ldlt.solve(-ne.b);
      if (ldlt.info() != Eigen::Success || !delta.allFinite()) {
        result.status = IcpStatus::kNumericalFailure;
        break;
      }
      T = applyAbout(c, delta, T);
      const double step = delta.norm();
      stalled = step < 0.9 * best_step ? 0 : stalled + 1;
      best_step = std::min(best_step, step);
      if (step < options.convergence_tolerance ||
          (stalled >= 5 && best_step < 10.0 * options.convergence_tolerance)) {
        result.status = IcpStatus::kConverged;
        break;
      }
    }
    if (result.status == IcpStatus::kTooFewCorrespondences ||
        result.status == IcpStatus::kNumericalFailure)
      break;
  }
  if (!result.registered() || !isValidPose(T)) {
    if (result.registered()) result.status = IcpStatus::kNumericalFailure;
    result.T_world_ego = T_world_ego_init;
    return result;
  }
  result.T_world_ego = T;
  result.covariance_ego = egoCovariance(ne, c, T);
  return result;
}

}  // namespace slammot
