// C++17 wrapper of the fretwear C API: RAII, move-only handles, std::vector
// in and out, errors as fretwear::error carrying the status and the
// library's message. Header only; link the C library.
#ifndef FRETWEAR_HPP
#define FRETWEAR_HPP

#include <fretwear.h>

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fretwear {

class error : public std::runtime_error {
 public:
  error(int status, const std::string &msg)
      : std::runtime_error(msg.empty() ? fw_strerror(status) : msg),
        status_(status) {}
  int status() const noexcept { return status_; }

 private:
  int status_;
};

class params {
 public:
  explicit params(fw_units units) {
    int st = fw_params_create(units, &p_);
    if (st != FW_OK) throw error(st, fw_strerror(st));
  }
  params(params &&o) noexcept : p_(std::exchange(o.p_, nullptr)) {}
  params &operator=(params &&o) noexcept {
    std::swap(p_, o.p_);
    return *this;
  }
  params(const params &) = delete;
  params &operator=(const params &) = delete;
  ~params() { fw_params_destroy(p_); }

  params &set(fw_param key, double value) {
    check(fw_params_set(p_, key, value));
    return *this;
  }
  double get(fw_param key) const {
    double v = 0;
    check(fw_params_get(p_, key, &v));
    return v;
  }
  fw_params *get_c() const noexcept { return p_; }

  // General profiles (fretwear.h): a table (copied), a C function with its
  // user pointer (kept by the cases), or back to the closed form (7.1).
  params &set_profile_table(const std::vector<double> &x,
                            const std::vector<double> &f) {
    if (x.size() != f.size())
      throw error(FW_ERR_BAD_ARGUMENT, "set_profile_table: x and f differ in size");
    check(fw_params_set_profile_table(p_, x.size(), x.data(), f.data()));
    return *this;
  }
  params &set_profile_function(fw_profile_fn fn, void *user) {
    check(fw_params_set_profile_function(p_, fn, user));
    return *this;
  }
  params &clear_profile() {
    check(fw_params_clear_profile(p_));
    return *this;
  }

 private:
  void check(int st) const {
    if (st != FW_OK) throw error(st, fw_params_errmsg(p_));
  }
  fw_params *p_ = nullptr;
};

class contact_case {
 public:
  explicit contact_case(params &prm) {
    int st = fw_case_create(prm.get_c(), &c_);
    if (st != FW_OK) throw error(st, fw_params_errmsg(prm.get_c()));
  }
  // The case at N on a mesh chosen for a relative mesh error mesh_tol of
  // a(N) and W(N) (fw_case_create_for_mesh_tol).
  static contact_case for_mesh_tol(params &prm, double N, double mesh_tol) {
    fw_case *c = nullptr;
    int st = fw_case_create_for_mesh_tol(prm.get_c(), N, mesh_tol, &c);
    if (st != FW_OK) throw error(st, fw_params_errmsg(prm.get_c()));
    return contact_case(c);
  }
  contact_case(contact_case &&o) noexcept : c_(std::exchange(o.c_, nullptr)) {}
  contact_case &operator=(contact_case &&o) noexcept {
    std::swap(c_, o.c_);
    return *this;
  }
  contact_case(const contact_case &) = delete;
  contact_case &operator=(const contact_case &) = delete;
  ~contact_case() { fw_case_destroy(c_); }

  void step_cycle() { check(fw_step_cycle(c_)); }
  void step_block(double dN) { check(fw_step_block(c_, dN)); }
  // Like step_block, but returns the status for FW_ERR_STEP_REJECTED and
  // FW_ERR_NO_CONVERGENCE (the case is unchanged; retry smaller) and throws
  // only for other errors.
  int try_step_block(double dN) {
    int st = fw_step_block(c_, dN);
    if (st != FW_OK && st != FW_ERR_STEP_REJECTED &&
        st != FW_ERR_NO_CONVERGENCE)
      throw error(st, fw_case_errmsg(c_));
    return st;
  }

  // Adaptive blocks to N (+infinity: the closed-form asymptote).
  void advance(double N) { check(fw_advance(c_, N)); }
  void advance_to_steady_state(double N_max) {
    check(fw_advance_to_steady_state(c_, N_max));
  }
  void estimate_mesh_error() { check(fw_estimate_mesh_error(c_)); }
  double scalar_error(fw_scalar key, fw_error_kind kind) {
    double e = 0;
    check(fw_get_scalar_error(c_, key, kind, &e));
    return e;
  }
  std::vector<double> field_error(fw_field f, fw_error_kind kind,
                                  const std::vector<double> &x) {
    std::vector<double> out(x.size());
    check(fw_get_field_error(c_, f, kind, x.size(), x.data(), out.data()));
    return out;
  }

  std::vector<double> field(fw_field f, const std::vector<double> &x) {
    std::vector<double> out(x.size());
    check(fw_get_field(c_, f, x.size(), x.data(), out.data()));
    return out;
  }
  std::vector<double> pressure(const std::vector<double> &x) {
    return field(FW_FIELD_PRESSURE, x);
  }
  std::vector<double> shear(const std::vector<double> &x) {
    return field(FW_FIELD_SHEAR, x);
  }
  std::vector<double> slip(const std::vector<double> &x) {
    return field(FW_FIELD_SLIP, x);
  }
  std::vector<double> wear(const std::vector<double> &x) {
    return field(FW_FIELD_WEAR, x);
  }
  std::vector<double> sigma_xx(const std::vector<double> &x) {
    return field(FW_FIELD_SIGMA_XX, x);
  }
  std::vector<double> asymptotic(fw_field f, const std::vector<double> &x) {
    std::vector<double> out(x.size());
    check(fw_get_asymptotic_field(c_, f, x.size(), x.data(), out.data()));
    return out;
  }
  double scalar(fw_scalar key) {
    double v = 0;
    check(fw_get_scalar(c_, key, &v));
    return v;
  }
  std::vector<double> nodes() {
    size_t n = 0;
    check(fw_get_nodes(c_, 0, nullptr, &n));
    std::vector<double> x(n);
    check(fw_get_nodes(c_, n, x.data(), &n));
    return x;
  }
  fw_case *get_c() const noexcept { return c_; }

  // The load cycle, stresses below the surface, fatigue parameters (the C
  // calls fw_cycle_*, fw_fatigue_*; layouts as there). x and z of the same
  // length (std::invalid_argument otherwise).
  std::vector<double> cycle_shear(fw_branch b, double load_ratio,
                                  const std::vector<double> &x) {
    std::vector<double> out(x.size());
    check(fw_cycle_get_shear(c_, b, load_ratio, x.size(), x.data(),
                             out.data()));
    return out;
  }
  // 4 values per point: sxx, szz, sxz, syy.
  std::vector<double> stress(fw_branch b, double load_ratio, double nu,
                             const std::vector<double> &x,
                             const std::vector<double> &z) {
    same_size(x, z);
    std::vector<double> out(4 * x.size());
    check(fw_cycle_get_stress(c_, b, load_ratio, nu, x.size(), x.data(),
                              z.data(), out.data()));
    return out;
  }
  // 8 M values per point: [((i * 2 + branch) * M + j) * 4 + k].
  std::vector<double> stress_history(size_t M, double nu,
                                     const std::vector<double> &x,
                                     const std::vector<double> &z) {
    same_size(x, z);
    std::vector<double> out(8 * M * x.size());
    check(fw_cycle_get_stress_history(c_, M, nu, x.size(), x.data(),
                                      z.data(), out.data()));
    return out;
  }
  // 6 values per point: SWT, angle, Findley, angle, Fatemi-Socie, angle.
  std::vector<double> fatigue(const fw_fatigue_constants &k,
                              const std::vector<double> &x,
                              const std::vector<double> &z, size_t M = 21) {
    same_size(x, z);
    std::vector<double> out(6 * x.size());
    check(fw_fatigue_parameters(c_, &k, M, x.size(), x.data(), z.data(),
                                out.data()));
    return out;
  }
  // 6 values per point: point-method SWT, Findley, FS; line-method ones.
  std::vector<double> critical_distance(const fw_fatigue_constants &k,
                                        double L, double beta,
                                        const std::vector<double> &x,
                                        const std::vector<double> &z,
                                        size_t M = 21) {
    same_size(x, z);
    std::vector<double> out(6 * x.size());
    check(fw_fatigue_critical_distance(c_, &k, M, L, beta, x.size(),
                                       x.data(), z.data(), out.data()));
    return out;
  }
  std::vector<double> ruiz(const std::vector<double> &x, size_t M = 21) {
    std::vector<double> out(x.size());
    check(fw_fatigue_ruiz(c_, M, x.size(), x.data(), out.data()));
    return out;
  }
  // K_p, K_q, K_sigma.
  std::array<double, 3> singularity_strengths() {
    std::array<double, 3> K{};
    check(fw_get_singularity_strengths(c_, &K[0], &K[1], &K[2]));
    return K;
  }

 private:
  explicit contact_case(fw_case *c) : c_(c) {}
  void check(int st) {
    if (st != FW_OK) throw error(st, fw_case_errmsg(c_));
  }
  static void same_size(const std::vector<double> &x,
                        const std::vector<double> &z) {
    if (x.size() != z.size())
      throw std::invalid_argument("fretwear: x and z differ in length");
  }
  fw_case *c_ = nullptr;
};

}  // namespace fretwear
#endif
