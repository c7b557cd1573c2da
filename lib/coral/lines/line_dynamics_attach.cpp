/// Attachment nodes of lines::LineDynamics: line nodes (interior, or an end that is not driven by a
/// body) whose position is an interface unknown of the coupled system, e.g. the riser node in a keel
/// guide or the riser top held by a tensioner (doc/drafts/sim-connectors.md §Theory).
///
/// An attachment node is handled exactly like a driven end: its three position unknowns are
/// prescribed in the line's Newton solve (set_node_target), the line returns the force on the
/// support (the R rows of those unknowns before they are zeroed) and the Schur complement of its
/// dynamic tangent on ALL interface unknowns d = (driven ends, attachment nodes):
///   S = J_dd − J_df J_ff⁻¹ J_fd,   X = −J_ff⁻¹ J_fd (free response, also the predictor),
/// with the same Newmark relations as the ends (∂v/∂x = 2/dt, ∂a/∂x = 4/dt²). The end columns of X
/// and the end–end block of S are those of line_dynamics.cpp (computed with the nodes prescribed);
/// this file adds the node columns and the blocks that involve a node.
#include <array>
#include <string>

#include "coral/core/error.hpp"
#include "coral/lines/line_dynamics.hpp"

namespace coral::lines {

namespace {
constexpr int kBand = 14;
constexpr int kWidth = 2 * kBand + 1;
}  // namespace

struct LineDynamics::AttachData {
  std::vector<int> node;                         ///< line node of each attachment
  std::vector<int> dof;                          ///< 3 position unknowns per attachment
  std::vector<Vec3> target, react;               ///< trial position [m], R rows (force on the line) [N]
  std::vector<std::array<double, kWidth>> jrow, jcol;  ///< raw tangent rows/cols of `dof`
  Eigen::MatrixXd X;                             ///< n × 3K: −J_ff⁻¹ J_f,node
  Eigen::MatrixXd S;                             ///< (ndof + 3K)²: condensed tangent on ends + nodes
  VecX work;
};

int LineDynamics::add_attachment_node(int node) {
  if (node < 0 || node > model_.element_count())
    throw ConfigError("line '" + model_.name + "': attachment node " + std::to_string(node) + " out of range");
  for (int e = 0; e < 2; ++e)
    if (driven_[e] && node == (e == 0 ? 0 : model_.element_count()))
      throw ConfigError("line '" + model_.name + "': node " + std::to_string(node) +
                        " is a driven end; drive it with set_end_target");
  if (!attach_) attach_ = std::make_shared<AttachData>();
  AttachData& a = *attach_;
  for (int n : a.node)
    if (n == node) throw ConfigError("line '" + model_.name + "': node " + std::to_string(node) + " attached twice");
  a.node.push_back(node);
  const int r = LineModel::r_index(node);
  for (int k = 0; k < 3; ++k) {
    a.dof.push_back(r + k);
    fixed_[static_cast<size_t>(r + k)] = 1;
  }
  a.target.push_back(y_.segment<3>(r));
  a.react.push_back(Vec3::Zero());
  a.jrow.resize(a.dof.size());
  a.jcol.resize(a.dof.size());
  a.X.setZero(n_, static_cast<Eigen::Index>(a.dof.size()));
  a.work.setZero(n_);
  factored_ = false;
  condensed_ = false;
  // reaction of the committed state at the new node (force on the support)
  update_kinematics();
  assemble(false);
  return static_cast<int>(a.node.size()) - 1;
}

int LineDynamics::attachment_count() const { return attach_ ? static_cast<int>(attach_->node.size()) : 0; }

int LineDynamics::attachment_node(int k) const { return attach_->node[static_cast<size_t>(k)]; }

void LineDynamics::set_node_target(int k, const Vec3& position) { attach_->target[static_cast<size_t>(k)] = position; }

Vec3 LineDynamics::trial_node_force(int k) const { return -attach_->react[static_cast<size_t>(k)]; }

void LineDynamics::apply_targets(bool from_prediction, bool kinematic) {
  auto reference = [&](int d) { return from_prediction ? predicted(d, kinematic) : y_[d]; };
  const bool linear = opt_.end_predictor && factored_;
  if (linear && (ndof_ > 0 || attach_) && !condensed_) condense();
  if (linear)  // driven ends: the free unknowns follow their move linearly
    for (int c = 0; c < ndof_; ++c) {
      const int d = dof_[c];
      const int e = d >= node_index_[1] && driven_[1] ? 1 : 0;
      const double delta = target_x_[e][d - node_index_[e]] - reference(d);
      if (delta != 0.0) y_ += X_.col(c) * delta;
    }
  for (int e = 0; e < 2; ++e)
    if (driven_[e]) y_.segment<3>(node_index_[e]) = target_x_[e];
  if (!attach_) return;
  AttachData& a = *attach_;
  if (linear)  // attachment nodes likewise, from the iterate after the ends' move
    for (size_t c = 0; c < a.dof.size(); ++c) {
      const double delta = a.target[c / 3][static_cast<int>(c % 3)] - reference(a.dof[c]);
      if (delta != 0.0) y_ += a.X.col(static_cast<Eigen::Index>(c)) * delta;
    }
  for (size_t k = 0; k < a.node.size(); ++k) y_.segment<3>(LineModel::r_index(a.node[k])) = a.target[k];
}

void LineDynamics::attach_react() {
  AttachData& a = *attach_;
  for (size_t k = 0; k < a.node.size(); ++k) a.react[k] = R_.segment<3>(LineModel::r_index(a.node[k]));
}

void LineDynamics::attach_capture() {
  AttachData& a = *attach_;
  for (size_t c = 0; c < a.dof.size(); ++c) {
    const int d = a.dof[c];
    fixed_[static_cast<size_t>(d)] = 1;  // kept prescribed whatever rebuilt the flags of the ends
    for (int k = 0; k < kWidth; ++k) {
      const int j = d + k - kBand;
      const bool in = J_.in_band(d, j);
      a.jrow[c][static_cast<size_t>(k)] = in ? J_(d, j) : 0.0;
      a.jcol[c][static_cast<size_t>(k)] = in ? J_(j, d) : 0.0;
    }
  }
}

void LineDynamics::attach_condense() const {
  AttachData& a = *attach_;
  const int na = static_cast<int>(a.dof.size()), nt = ndof_ + na;
  for (int c = 0; c < na; ++c) {
    a.X.col(c).setZero();
    const int d = a.dof[static_cast<size_t>(c)];
    for (int k = 0; k < kWidth; ++k) {
      const int i = d + k - kBand;
      if (i >= 0 && i < n_ && !fixed_[static_cast<size_t>(i)]) a.X(i, c) = a.jcol[static_cast<size_t>(c)][static_cast<size_t>(k)];
    }
  }
  if (na > 0) {  // one sweep for all columns (same bits as a solve per column)
    F_.solve_many(a.X.data(), na, static_cast<size_t>(a.X.rows()));
    a.X.leftCols(na) = -a.X.leftCols(na);
  }
  a.S.setZero(nt, nt);
  a.S.topLeftCorner(ndof_, ndof_) = S_.topLeftCorner(ndof_, ndof_);
  // interface unknown q: its raw row, its dof and its free-response column
  auto row = [&](int q) -> const double* {
    return q < ndof_ ? jrow_[q] : a.jrow[static_cast<size_t>(q - ndof_)].data();
  };
  auto dof = [&](int q) { return q < ndof_ ? dof_[q] : a.dof[static_cast<size_t>(q - ndof_)]; };
  auto xcol = [&](int q, int j) { return q < ndof_ ? X_(j, q) : a.X(j, q - ndof_); };
  for (int r = 0; r < nt; ++r) {
    const double* jr = row(r);
    const int dr = dof(r);
    for (int c = 0; c < nt; ++c) {
      if (r < ndof_ && c < ndof_) continue;
      const int dc = dof(c);
      double s = 0.0;
      for (int k = 0; k < kWidth; ++k) {
        const int j = dr + k - kBand;
        if (j < 0 || j >= n_) continue;
        if (j == dc)
          s += jr[k];
        else if (!fixed_[static_cast<size_t>(j)])
          s += jr[k] * xcol(c, j);
      }
      a.S(r, c) = s;
    }
  }
}

Mat3 LineDynamics::interface_stiffness(int i, int j) const {
  auto offset = [&](int p) {
    if (p < 2) {
      if (!driven_[p]) return -1;
      return (p == 1 && driven_[0]) ? 3 : 0;
    }
    return ndof_ + 3 * (p - 2);
  };
  const int oi = offset(i), oj = offset(j);
  if (oi < 0 || oj < 0 || !factored_) return Mat3::Zero();
  if (!condensed_) condense();
  if (!attach_) return S_.block<3, 3>(oi, oj);
  return attach_->S.block<3, 3>(oi, oj);
}

}  // namespace coral::lines
