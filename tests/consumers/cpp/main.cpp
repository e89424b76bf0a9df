// A C++ program outside the source tree, through the installed wrapper.
#include <cstdio>
#include <fretwear.hpp>

int main() {
  fretwear::params p(FW_UNITS_DIMENSIONLESS);
  p.set(FW_P_BAR, 0.631e-5).set(FW_Q_BAR, 0.31e-5).set(FW_KW_BAR, 0.0495)
      .set(FW_D_BAR, 0.002).set(FW_GAMMA, 0).set(FW_NODES, 40);
  fretwear::contact_case c(p);
  for (int k = 0; k < 10; k++) c.step_cycle();
  std::printf("consumer C++: a(10) = %.6g\n", c.scalar(FW_SCALAR_A));
  try {
    p.set(FW_GAMMA, 2.0);
  } catch (const fretwear::error &e) {
    std::printf("refused as expected: %s\n", e.what());
    return 0;
  }
  return 1;
}
