// The C++ wrapper against the C API on the same case (identical doubles),
// its exceptions (status and message), and its move-only handles.
#include <fretwear.hpp>

#include <cstdio>
#include <cstring>
#include <type_traits>

static int failures = 0;
#define EXPECT(cond)                                              \
  do {                                                            \
    if (!(cond)) {                                                \
      std::printf("FAILED %s:%d: %s\n", __FILE__, __LINE__, #cond); \
      failures++;                                                 \
    }                                                             \
  } while (0)

static void paper(fretwear::params &p) {
  p.set(FW_P_BAR, 0.631e-5).set(FW_Q_BAR, 0.31e-5).set(FW_KW_BAR, 0.0495)
      .set(FW_D_BAR, 0.002).set(FW_GAMMA, 0.0).set(FW_MU, 0.5)
      .set(FW_NODES, 60).set(FW_SCHEME, FW_SCHEME_BDF2);
}

int main() {
  static_assert(!std::is_copy_constructible<fretwear::contact_case>::value,
                "cases are move-only");
  static_assert(std::is_nothrow_move_constructible<fretwear::contact_case>::value,
                "cases move without throwing");
  fretwear::params prm(FW_UNITS_DIMENSIONLESS);
  paper(prm);
  fretwear::contact_case cs(prm);

  // the same case through the C API
  fw_case *c = nullptr;
  EXPECT(fw_case_create(prm.get_c(), &c) == FW_OK);
  for (int k = 1; k <= 20; k++) {
    cs.step_block(10.0 * k);
    EXPECT(fw_step_block(c, 10.0 * k) == FW_OK);
  }
  std::vector<double> x = {0.0, 2e-3, 4e-3, 5e-3, -6e-3};
  auto p = cs.pressure(x), s = cs.sigma_xx(x);
  std::vector<double> pc(x.size()), sc(x.size());
  fw_get_pressure(c, x.size(), x.data(), pc.data());
  fw_get_sigma_xx(c, x.size(), x.data(), sc.data());
  EXPECT(p == pc);  // bit for bit: the wrapper adds no arithmetic
  EXPECT(s == sc);
  // the load cycle and the fatigue parameters, bit for bit
  std::vector<double> zs = {0.0, 1e-3, 2e-4, 0.0, 3e-3};
  fw_fatigue_constants k = {FW_FATIGUE_SWT | FW_FATIGUE_FINDLEY, 0.3, 0.3, 0,
                            0};
  auto st = cs.stress(FW_BRANCH_RELOAD, 0.2, 0.3, x, zs);
  auto fa = cs.fatigue(k, x, zs, 5);
  std::vector<double> stc(4 * x.size()), fac(6 * x.size());
  EXPECT(fw_cycle_get_stress(c, FW_BRANCH_RELOAD, 0.2, 0.3, x.size(), x.data(),
                             zs.data(), stc.data()) == FW_OK);
  EXPECT(fw_fatigue_parameters(c, &k, 5, x.size(), x.data(), zs.data(),
                               fac.data()) == FW_OK);
  EXPECT(st == stc);
  for (size_t i = 0; i < x.size(); i++)
    for (int q = 0; q < 4; q++) EXPECT(fa[6 * i + q] == fac[6 * i + q]);
  bool threw = false;
  try {
    cs.stress(FW_BRANCH_UNLOAD, 0.0, 0.3, x, std::vector<double>(2, 0.0));
  } catch (const std::invalid_argument &) {
    threw = true;
  }
  EXPECT(threw);
  double a = 0;
  fw_get_half_width(c, &a);
  EXPECT(cs.scalar(FW_SCALAR_A) == a);
  EXPECT(cs.nodes().size() > 2 && cs.nodes().back() == a);
  // the mesh chosen for a tolerance, the same n and a(N) through both
  {
    fretwear::contact_case ct = fretwear::contact_case::for_mesh_tol(prm, 1e3, 1e-2);
    fw_case *cc = nullptr;
    EXPECT(fw_case_create_for_mesh_tol(prm.get_c(), 1e3, 1e-2, &cc) == FW_OK);
    double n = 0, ac = 0;
    fw_get_scalar(cc, FW_SCALAR_NODES, &n);
    fw_get_half_width(cc, &ac);
    EXPECT(ct.scalar(FW_SCALAR_NODES) == n && n >= 50);
    EXPECT(ct.scalar(FW_SCALAR_A) == ac);
    fw_case_destroy(cc);
    bool refused = false;
    try {
      fretwear::contact_case::for_mesh_tol(prm, 1e3, 2.0);
    } catch (const fretwear::error &e) {
      refused = e.status() == FW_ERR_BAD_ARGUMENT &&
                std::strstr(e.what(), "mesh_tol") != nullptr;
    }
    EXPECT(refused);
  }
  // adaptive blocks and the error estimates, the same through both
  cs.advance(5e3);
  EXPECT(fw_advance(c, 5e3) == FW_OK);
  double ea = 0;
  EXPECT(fw_get_scalar_error(c, FW_SCALAR_A, FW_ERROR_TIME, &ea) == FW_OK);
  EXPECT(cs.scalar_error(FW_SCALAR_A, FW_ERROR_TIME) == ea && ea > 0);
  std::vector<double> ep(x.size());
  fw_get_field_error(c, FW_FIELD_PRESSURE, FW_ERROR_TIME, x.size(), x.data(),
                     ep.data());
  EXPECT(cs.field_error(FW_FIELD_PRESSURE, FW_ERROR_TIME, x) == ep);
  try { /* the mesh part needs fw_estimate_mesh_error first */
    cs.scalar_error(FW_SCALAR_A, FW_ERROR_MESH);
    EXPECT(false);
  } catch (const fretwear::error &e) {
    EXPECT(e.status() == FW_ERR_DOMAIN);
  }
  fw_case_destroy(c);

  // errors are exceptions with the status and the library's message
  try {
    prm.set(FW_GAMMA, 1.5);
    EXPECT(false);
  } catch (const fretwear::error &e) {
    EXPECT(e.status() == FW_ERR_BAD_PARAM);
    EXPECT(std::strstr(e.what(), "gamma") != nullptr);
  }
  try {
    cs.step_block(-1);
    EXPECT(false);
  } catch (const fretwear::error &e) {
    EXPECT(e.status() == FW_ERR_BAD_ARGUMENT);
  }
  fretwear::params nomu(FW_UNITS_DIMENSIONLESS);
  paper(nomu);
  fretwear::params bad(FW_UNITS_DIMENSIONLESS);
  bad.set(FW_P_BAR, 0.631e-5).set(FW_Q_BAR, 0.7e-5).set(FW_KW_BAR, 0.05)
      .set(FW_D_BAR, 0.002).set(FW_GAMMA, 0);
  try {
    fretwear::contact_case refused(bad);
    EXPECT(false);
  } catch (const fretwear::error &e) {
    EXPECT(e.status() == FW_ERR_BAD_PARAM);
    EXPECT(std::strstr(e.what(), "Q_bar") != nullptr);
  }

  // a tabulated profile: the same case as through the C API, bit for bit;
  // a table of unequal lengths is an exception
  {
    fretwear::params tp(FW_UNITS_DIMENSIONLESS);
    tp.set(FW_P_BAR, 0.631e-5).set(FW_Q_BAR, 0.31e-5).set(FW_KW_BAR, 0.0495)
        .set(FW_GAMMA, 0.0).set(FW_NODES, 60);
    std::vector<double> tx, tf;
    for (int k = 0; k < 49; k++) {
      tx.push_back(0.012 * k / 48);
      tf.push_back(tx.back() > 0.002 ? 0.5 * (tx.back() - 0.002) * (tx.back() - 0.002) : 0.0);
    }
    tp.set_profile_table(tx, tf);
    fretwear::contact_case tc(tp);
    fw_case *c2 = nullptr;
    EXPECT(fw_case_create(tp.get_c(), &c2) == FW_OK);
    double cs2 = 0;
    fw_get_stick_half_width(c2, &cs2);
    EXPECT(tc.scalar(FW_SCALAR_C_STAR) == cs2);
    fw_case_destroy(c2);
    try {
      tf.pop_back();
      tp.set_profile_table(tx, tf);
      EXPECT(false);
    } catch (const fretwear::error &e) {
      EXPECT(e.status() == FW_ERR_BAD_ARGUMENT);
    }
    tp.clear_profile();
  }

  // moving keeps the state; the moved-from handle is empty and safe
  double N = cs.scalar(FW_SCALAR_N);
  fretwear::contact_case moved(std::move(cs));
  EXPECT(moved.scalar(FW_SCALAR_N) == N);
  cs = std::move(moved);  // and back
  EXPECT(cs.scalar(FW_SCALAR_N) == N);
  std::printf(failures ? "%d C++ checks failed\n" : "C++ wrapper checks passed\n",
              failures);
  return failures != 0;
}
