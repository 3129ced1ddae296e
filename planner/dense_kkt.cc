#include "planner/dense_kkt.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#ifndef SPATULA_DENSE_KKT

namespace spatula::planner {

bool DenseKktAvailable() { return false; }

int OptimizeWithDenseKkt(Ipopt::IpoptApplication&, Ipopt::TNLP*) { return Ipopt::Invalid_Option; }

}  // namespace spatula::planner

#else

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <IpDenseVector.hpp>
#include <IpTNLPAdapter.hpp>

// From third_party/ipopt-3.11.9 (Ipopt's own headers of the installed
// release, which Debian does not install).
#include "IpAugSystemSolver.hpp"
#include "IpGenTMatrix.hpp"
#include "IpSymTMatrix.hpp"

extern "C" {
// LAPACK, Fortran calling convention (gfortran: the character argument's
// hidden length last).
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work, const int* lwork,
             int* info, std::size_t uplo_len);
void dsytrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv,
             double* b, const int* ldb, int* info, std::size_t uplo_len);
}

namespace Ipopt {
// Ipopt 3.11.9's AlgorithmBuilder (Algorithm/IpAlgBuilder.hpp), as far as
// this file uses it: its constructor takes the custom AugSystemSolver that
// linear_solver=custom selects. The class is defined in libipopt (its vtable
// too: BuildIpoptObjects is its key function); the declaration must only
// agree on the base and the one member, which give its size.
class IpoptAlgorithm;
class AlgorithmBuilder : public ReferencedObject {
 public:
  AlgorithmBuilder(SmartPtr<AugSystemSolver> custom_solver = NULL);
  virtual ~AlgorithmBuilder() {}
  virtual void BuildIpoptObjects(const Journalist& jnlst, const OptionsList& options, const std::string& prefix,
                                 const SmartPtr<NLP>& nlp, SmartPtr<IpoptNLP>& ip_nlp, SmartPtr<IpoptData>& ip_data,
                                 SmartPtr<IpoptCalculatedQuantities>& ip_cq);
  virtual SmartPtr<IpoptAlgorithm> BuildBasicAlgorithm(const Journalist& jnlst, const OptionsList& options,
                                                       const std::string& prefix);

 private:
  AlgorithmBuilder(const AlgorithmBuilder&);
  void operator=(const AlgorithmBuilder&);
  SmartPtr<AugSystemSolver> custom_solver_;
};
}  // namespace Ipopt

namespace spatula::planner {
namespace {

using Ipopt::DenseVector;
using Ipopt::ESymSolverStatus;
using Ipopt::Index;
using Ipopt::Matrix;
using Ipopt::Number;
using Ipopt::SmartPtr;
using Ipopt::SymMatrix;
using Ipopt::TaggedObject;
using Ipopt::Vector;

// The values of a vector Ipopt made in one of the TNLP's spaces (dense, or
// homogeneous: one value for all).
const Number* Values(const Vector& v) {
  const auto* d = dynamic_cast<const DenseVector*>(&v);
  return d == nullptr ? nullptr : d->ExpandedValues();
}

Number* MutableValues(Vector& v) {
  auto* d = dynamic_cast<DenseVector*>(&v);
  return d == nullptr ? nullptr : d->Values();
}

// Ipopt's augmented system (IpAugSystemSolver.hpp):
//
//   [ W_f W + D_x + dx I   0            J_c^T        J_d^T      ] [x  ]   [r_x]
//   [ 0                    D_s + ds I   0            -I         ] [s  ] = [r_s]
//   [ J_c                  0            D_c - dc I   0          ] [y_c]   [r_c]
//   [ J_d                  -I           0            D_d - dd I ] [y_d]   [r_d]
//
// (D_c and D_d are absent but in the restoration phase, where they are minus
// the eliminated p and n variables' inverse barrier terms.) With the
// diagonals S = D_s + ds and E = S^-1 - D_d + dd, and G = E^-1:
// s = S^-1 (r_s + y_d), y_d = G (J_d x - r_d - S^-1 r_s), and
//
//   [ A    J_c^T      ] [x  ]   [r_x + J_d^T G (r_d + S^-1 r_s)]
//   [ J_c  D_c - dc I ] [y_c] = [r_c                           ],  A = W_f W + D_x + dx I + J_d^T G J_d.
//
// Eliminating s (pivots S) and then y_d (pivots -E) takes their signs off
// the full system's inertia: with S > 0 and E > 0, as Ipopt's barrier terms
// make them, m_d positive and m_d negative eigenvalues, and the full
// system's negative count is m_d plus the reduced matrix's.
class DenseAugSystemSolver : public Ipopt::AugSystemSolver {
 public:
  bool InitializeImpl(const Ipopt::OptionsList&, const std::string&) override {
    have_factor_ = false;
    w_tag_ = jc_tag_ = jd_tag_ = 0;
    have_dense_ = false;
    return true;
  }

  ESymSolverStatus MultiSolve(const SymMatrix* W, double W_factor, const Vector* D_x, double delta_x,
                              const Vector* D_s, double delta_s, const Matrix* J_c, const Vector* D_c,
                              double delta_c, const Matrix* J_d, const Vector* D_d, double delta_d,
                              std::vector<SmartPtr<const Vector>>& rhs_xV, std::vector<SmartPtr<const Vector>>& rhs_sV,
                              std::vector<SmartPtr<const Vector>>& rhs_cV, std::vector<SmartPtr<const Vector>>& rhs_dV,
                              std::vector<SmartPtr<Vector>>& sol_xV, std::vector<SmartPtr<Vector>>& sol_sV,
                              std::vector<SmartPtr<Vector>>& sol_cV, std::vector<SmartPtr<Vector>>& sol_dV,
                              bool check_NegEVals, Index numberOfNegEVals) override {
    if (rhs_xV.empty()) return Ipopt::SYMSOLVER_SUCCESS;
    const ESymSolverStatus factored = Factor(W, W_factor, D_x, delta_x, D_s, delta_s, J_c, D_c, delta_c, J_d, D_d,
                                             delta_d, *rhs_xV[0], *rhs_cV[0], *rhs_dV[0]);
    if (factored != Ipopt::SYMSOLVER_SUCCESS) return factored;
    if (check_NegEVals && num_neg_ != numberOfNegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;
    for (size_t k = 0; k < rhs_xV.size(); ++k) {
      if (!SolveOne(*rhs_xV[k], *rhs_sV[k], *rhs_cV[k], *rhs_dV[k], *sol_xV[k], *sol_sV[k], *sol_cV[k],
                    *sol_dV[k])) {
        return Ipopt::SYMSOLVER_FATAL_ERROR;
      }
    }
    return Ipopt::SYMSOLVER_SUCCESS;
  }

  Index NumberOfNegEVals() const override { return num_neg_; }
  bool ProvidesInertia() const override { return true; }
  // No better factorisation to fall back on: Bunch-Kaufman already pivots
  // for stability, and a singular system is left to Ipopt to perturb.
  bool IncreaseQuality() override { return false; }

 private:
  // Dense copies of W (n x n, column-major), J_c (m_c x n) and J_d (m_d x n);
  // Factor calls it when Ipopt's tags say they changed.
  bool MakeDense(const SymMatrix& W, const Matrix& J_c, const Matrix& J_d, const Vector& like_x, const Vector& like_c,
                 const Vector& like_d) {
    n_ = like_x.Dim();
    mc_ = like_c.Dim();
    md_ = like_d.Dim();
    w_.assign(static_cast<size_t>(n_) * n_, 0.0);
    jc_.assign(static_cast<size_t>(mc_) * n_, 0.0);
    jd_.assign(static_cast<size_t>(md_) * n_, 0.0);
    // The TNLP's own triplets, when Ipopt hands them over unwrapped (no NLP
    // scaling, outside the restoration phase): read directly. Otherwise
    // products with the unit vectors, which work for any Matrix.
    const bool w_read = ReadTriplets(W, &w_);
    const bool jc_read = ReadTriplets(J_c, mc_, &jc_);
    const bool jd_read = ReadTriplets(J_d, md_, &jd_);
    if (!(w_read && jc_read && jd_read) &&
        !MultiplyOut(W, J_c, J_d, like_x, like_c, like_d, !w_read, !jc_read, !jd_read)) {
      return false;
    }
    w_tag_ = W.GetTag();
    jc_tag_ = J_c.GetTag();
    jd_tag_ = J_d.GetTag();
    have_dense_ = true;
    have_factor_ = false;
    return true;
  }

  // A symmetric triplet matrix (one triangle, Fortran indices, repeats
  // summed) into the column-major n x n `dense`. False if W is another kind.
  bool ReadTriplets(const SymMatrix& W, std::vector<double>* dense) const {
    const auto* t = dynamic_cast<const Ipopt::SymTMatrix*>(&W);
    if (t == nullptr || t->Dim() != n_) return false;
    const Index* rows = t->Irows();
    const Index* cols = t->Jcols();
    const Number* values = t->Values();
    for (Index k = 0; k < t->Nonzeros(); ++k) {
      const Index r = rows[k] - 1, c = cols[k] - 1;
      (*dense)[static_cast<size_t>(c) * n_ + r] += values[k];
      if (r != c) (*dense)[static_cast<size_t>(r) * n_ + c] += values[k];
    }
    return true;
  }

  // A general triplet matrix of `m` rows into the row-major m x n `dense`.
  bool ReadTriplets(const Matrix& J, Index m, std::vector<double>* dense) const {
    if (m == 0) return true;
    const auto* t = dynamic_cast<const Ipopt::GenTMatrix*>(&J);
    if (t == nullptr || t->NRows() != m || t->NCols() != n_) return false;
    const Index* rows = t->Irows();
    const Index* cols = t->Jcols();
    const Number* values = t->Values();
    for (Index k = 0; k < t->Nonzeros(); ++k) {
      (*dense)[static_cast<size_t>(rows[k] - 1) * n_ + (cols[k] - 1)] += values[k];
    }
    return true;
  }

  // The dense copies of the matrices flagged, column by column.
  bool MultiplyOut(const SymMatrix& W, const Matrix& J_c, const Matrix& J_d, const Vector& like_x,
                   const Vector& like_c, const Vector& like_d, bool do_w, bool do_c, bool do_d) {
    SmartPtr<Vector> e = like_x.MakeNew();
    SmartPtr<Vector> wx = like_x.MakeNew();
    SmartPtr<Vector> cx = like_c.MakeNew();
    SmartPtr<Vector> dx = like_d.MakeNew();
    for (Index j = 0; j < n_; ++j) {
      e->Set(0.0);
      Number* ev = MutableValues(*e);
      if (ev == nullptr) return false;
      ev[j] = 1.0;
      if (do_w) {
        W.MultVector(1.0, *e, 0.0, *wx);
        const Number* wv = Values(*wx);
        if (wv == nullptr) return false;
        std::copy(wv, wv + n_, w_.begin() + static_cast<std::ptrdiff_t>(j) * n_);
      }
      if (do_c && mc_ > 0) {
        J_c.MultVector(1.0, *e, 0.0, *cx);
        const Number* cv = Values(*cx);
        if (cv == nullptr) return false;
        for (Index i = 0; i < mc_; ++i) jc_[static_cast<size_t>(i) * n_ + j] = cv[i];  // row-major
      }
      if (do_d && md_ > 0) {
        J_d.MultVector(1.0, *e, 0.0, *dx);
        const Number* dv = Values(*dx);
        if (dv == nullptr) return false;
        for (Index i = 0; i < md_; ++i) jd_[static_cast<size_t>(i) * n_ + j] = dv[i];  // row-major
      }
    }
    return true;
  }

  ESymSolverStatus Factor(const SymMatrix* W, double W_factor, const Vector* D_x, double delta_x, const Vector* D_s,
                          double delta_s, const Matrix* J_c, const Vector* D_c, double delta_c, const Matrix* J_d,
                          const Vector* D_d, double delta_d, const Vector& like_x, const Vector& like_c,
                          const Vector& like_d) {
    if (W == nullptr || J_c == nullptr || J_d == nullptr) return Ipopt::SYMSOLVER_FATAL_ERROR;
    const bool dense_same = have_dense_ && !W->HasChanged(w_tag_) && !J_c->HasChanged(jc_tag_) &&
                            !J_d->HasChanged(jd_tag_);
    const auto tag_of = [](const Vector* v) { return v == nullptr ? TaggedObject::Tag(0) : v->GetTag(); };
    if (dense_same && have_factor_ && W_factor == w_factor_ && delta_x == delta_x_ && delta_s == delta_s_ &&
        delta_c == delta_c_ && delta_d == delta_d_ && tag_of(D_x) == dx_tag_ && tag_of(D_s) == ds_tag_ &&
        tag_of(D_c) == dc_tag_ && tag_of(D_d) == dd_tag_) {
      return factor_status_;
    }
    if (!dense_same && !MakeDense(*W, *J_c, *J_d, like_x, like_c, like_d)) return Ipopt::SYMSOLVER_FATAL_ERROR;
    const Number* dxv = D_x == nullptr ? nullptr : Values(*D_x);
    const Number* dsv = D_s == nullptr ? nullptr : Values(*D_s);
    const Number* dcv = D_c == nullptr ? nullptr : Values(*D_c);
    const Number* ddv = D_d == nullptr ? nullptr : Values(*D_d);
    if ((D_x != nullptr && dxv == nullptr) || (D_s != nullptr && dsv == nullptr) ||
        (D_c != nullptr && dcv == nullptr) || (D_d != nullptr && ddv == nullptr)) {
      return Ipopt::SYMSOLVER_FATAL_ERROR;
    }
    // The eliminated diagonals. Ipopt's barrier terms make S and E positive;
    // were one not, the inertia count below would not hold, and the system
    // is reported singular for Ipopt to perturb.
    s_inv_.resize(md_);
    g_.resize(md_);
    for (Index i = 0; i < md_; ++i) {
      const double s = (dsv == nullptr ? 0.0 : dsv[i]) + delta_s;
      if (!(s > 0)) return Ipopt::SYMSOLVER_SINGULAR;  // Ipopt's slack block is positive; perturb otherwise
      s_inv_[i] = 1.0 / s;
      const double e = s_inv_[i] - (ddv == nullptr ? 0.0 : ddv[i]) + delta_d;
      if (!(e > 0)) return Ipopt::SYMSOLVER_SINGULAR;  // as for S: not the barrier's sign
      g_[i] = 1.0 / e;
    }
    // The reduced matrix, column-major, lower triangle used.
    dim_ = n_ + mc_;
    k_.assign(static_cast<size_t>(dim_) * dim_, 0.0);
    auto K = [&](Index r, Index c) -> double& { return k_[static_cast<size_t>(c) * dim_ + r]; };
    for (Index c = 0; c < n_; ++c) {
      for (Index r = c; r < n_; ++r) K(r, c) = W_factor * w_[static_cast<size_t>(c) * n_ + r];
      K(c, c) += (dxv == nullptr ? 0.0 : dxv[c]) + delta_x;
    }
    // + J_d^T G J_d: one rank-1 update per inequality row, lower triangle.
    for (Index i = 0; i < md_; ++i) {
      const double* row = jd_.data() + static_cast<size_t>(i) * n_;
      const double gi = g_[i];
      for (Index c = 0; c < n_; ++c) {
        const double a = gi * row[c];
        if (a == 0.0) continue;
        double* col = k_.data() + static_cast<size_t>(c) * dim_;
        for (Index r = c; r < n_; ++r) col[r] += a * row[r];
      }
    }
    for (Index i = 0; i < mc_; ++i) {
      for (Index c = 0; c < n_; ++c) K(n_ + i, c) = jc_[static_cast<size_t>(i) * n_ + c];
      K(n_ + i, n_ + i) = (dcv == nullptr ? 0.0 : dcv[i]) - delta_c;
    }
    // Bunch-Kaufman: K = L D L^T, D of 1x1 and 2x2 blocks.
    ipiv_.assign(dim_, 0);
    int info = 0;
    const char uplo = 'L';
    const int n = dim_;
    int lwork = -1;
    double work_size = 0;
    dsytrf_(&uplo, &n, k_.data(), &n, ipiv_.data(), &work_size, &lwork, &info, 1);
    lwork = std::max(1, static_cast<int>(work_size));
    work_.resize(lwork);
    dsytrf_(&uplo, &n, k_.data(), &n, ipiv_.data(), work_.data(), &lwork, &info, 1);
    w_factor_ = W_factor;
    delta_x_ = delta_x;
    delta_s_ = delta_s;
    delta_c_ = delta_c;
    delta_d_ = delta_d;
    dx_tag_ = tag_of(D_x);
    ds_tag_ = tag_of(D_s);
    dc_tag_ = tag_of(D_c);
    dd_tag_ = tag_of(D_d);
    have_factor_ = true;
    if (info < 0) {
      factor_status_ = Ipopt::SYMSOLVER_FATAL_ERROR;
      return factor_status_;
    }
    // Inertia from D. Only an exact zero (or a non-finite) pivot counts as
    // singular: a pivot small against the matrix's largest entry is normal
    // here (the eliminated rows near their bounds put entries of 1e10 and
    // more into A), and a rank-deficient J_c shows as too few negative
    // eigenvalues, which Ipopt treats as singularity (PDFullSpaceSolver).
    Index neg = 0;
    bool singular = info > 0;
    for (Index k = 0; k < dim_ && !singular;) {
      if (ipiv_[k] > 0) {
        const double d = K(k, k);
        if (d == 0.0 || !std::isfinite(d)) singular = true;
        if (d < 0) ++neg;
        k += 1;
      } else {
        // A 2x2 block (rows k, k+1): its determinant is negative by the
        // pivoting rule, one eigenvalue of each sign.
        const double a = K(k, k), b = K(k + 1, k), c = K(k + 1, k + 1);
        const double det = a * c - b * b;
        if (det == 0.0 || !std::isfinite(det)) singular = true;
        if (det < 0) {
          neg += 1;
        } else if (a + c < 0) {
          neg += 2;
        }
        k += 2;
      }
    }
    num_neg_ = neg + md_;
    factor_status_ = singular ? Ipopt::SYMSOLVER_SINGULAR : Ipopt::SYMSOLVER_SUCCESS;
    return factor_status_;
  }

  bool SolveOne(const Vector& rhs_x, const Vector& rhs_s, const Vector& rhs_c, const Vector& rhs_d, Vector& sol_x,
                Vector& sol_s, Vector& sol_c, Vector& sol_d) {
    const Number* rx = Values(rhs_x);
    const Number* rs = Values(rhs_s);
    const Number* rc = Values(rhs_c);
    const Number* rd = Values(rhs_d);
    Number* x = MutableValues(sol_x);
    Number* s = MutableValues(sol_s);
    Number* yc = MutableValues(sol_c);
    Number* yd = MutableValues(sol_d);
    if ((n_ > 0 && (rx == nullptr || x == nullptr)) || (md_ > 0 && (rs == nullptr || rd == nullptr ||
                                                                    s == nullptr || yd == nullptr)) ||
        (mc_ > 0 && (rc == nullptr || yc == nullptr))) {
      return false;
    }
    b_.assign(dim_, 0.0);
    for (Index j = 0; j < n_; ++j) b_[j] = rx[j];
    for (Index i = 0; i < md_; ++i) {
      const double t = g_[i] * (rd[i] + s_inv_[i] * rs[i]);
      if (t == 0.0) continue;
      const double* row = jd_.data() + static_cast<size_t>(i) * n_;
      for (Index j = 0; j < n_; ++j) b_[j] += row[j] * t;
    }
    for (Index i = 0; i < mc_; ++i) b_[n_ + i] = rc[i];
    const char uplo = 'L';
    const int n = dim_, nrhs = 1;
    int info = 0;
    dsytrs_(&uplo, &n, &nrhs, k_.data(), &n, ipiv_.data(), b_.data(), &n, &info, 1);
    if (info != 0) return false;
    for (Index j = 0; j < n_; ++j) x[j] = b_[j];
    for (Index i = 0; i < mc_; ++i) yc[i] = b_[n_ + i];
    for (Index i = 0; i < md_; ++i) {
      const double* row = jd_.data() + static_cast<size_t>(i) * n_;
      double jx = 0;
      for (Index j = 0; j < n_; ++j) jx += row[j] * b_[j];
      yd[i] = g_[i] * (jx - rd[i] - s_inv_[i] * rs[i]);
      s[i] = s_inv_[i] * (rs[i] + yd[i]);
    }
    return true;
  }

  Index n_ = 0, mc_ = 0, md_ = 0, dim_ = 0;
  std::vector<double> w_, jc_, jd_;  // dense W (column-major), J_c and J_d (row-major)
  std::vector<double> s_inv_, g_;    // S^-1 and G of the eliminated blocks
  std::vector<double> k_;            // the reduced matrix's L D L^T factor (LAPACK's layout)
  std::vector<int> ipiv_;
  std::vector<double> work_, b_;
  bool have_dense_ = false, have_factor_ = false;
  TaggedObject::Tag w_tag_ = 0, jc_tag_ = 0, jd_tag_ = 0;
  TaggedObject::Tag dx_tag_ = 0, ds_tag_ = 0, dc_tag_ = 0, dd_tag_ = 0;
  double w_factor_ = 0, delta_x_ = 0, delta_s_ = 0, delta_c_ = 0, delta_d_ = 0;
  ESymSolverStatus factor_status_ = Ipopt::SYMSOLVER_FATAL_ERROR;
  Index num_neg_ = 0;
};

}  // namespace

bool DenseKktAvailable() { return true; }

int OptimizeWithDenseKkt(Ipopt::IpoptApplication& app, Ipopt::TNLP* tnlp) {
  SmartPtr<Ipopt::AugSystemSolver> solver = new DenseAugSystemSolver();
  SmartPtr<Ipopt::AlgorithmBuilder> builder = new Ipopt::AlgorithmBuilder(solver);
  SmartPtr<Ipopt::NLP> nlp = new Ipopt::TNLPAdapter(tnlp, ConstPtr(app.Jnlst()));
  return app.OptimizeNLP(nlp, builder);
}

}  // namespace spatula::planner

#endif  // SPATULA_DENSE_KKT
