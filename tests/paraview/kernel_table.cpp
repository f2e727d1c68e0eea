// Prints the engine's smoothing kernels W(r) (kernels/cubic_spline.hpp, kernels/wendland_c2.hpp) on
// a grid of r / h, one line per value: "NAME DIM H R W SUPPORT". kernel_match.py compares them
// with the SPH kernels of ParaView's VTK that the contour figures interpolate with.
#include <cstdio>
#include <initializer_list>

#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"

namespace {

template <class Kernel>
void print(const char* name, int dim, double h_m) {
  const Kernel kernel(h_m);
  for (int k = 0; k <= 44; ++k) {
    const double r_m = 0.05 * k * h_m;  // q from 0 to 2.2: both pieces and past the support
    std::printf("%s %d %.17g %.17g %.17g %.17g\n", name, dim, h_m, r_m, kernel.W(r_m), kernel.support());
  }
}

}  // namespace

int main() {
  using namespace sph::kernels;
  for (const double h_m : {1.3e-3, 3.0e-3}) {
    print<CubicSpline<2>>("cubic_spline", 2, h_m);
    print<CubicSpline<3>>("cubic_spline", 3, h_m);
    print<WendlandC2<2>>("wendland_c2", 2, h_m);
    print<WendlandC2<3>>("wendland_c2", 3, h_m);
  }
  return 0;
}
