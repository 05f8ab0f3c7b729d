// Consumer of the installed package: includes the umbrella header and
// checks one identity of the core.
#include <CGAL/Symmetry_detection.h>
#include <iostream>

int main()
{
  namespace SD = CGAL::Symmetry_detection;
  const SD::Sim3_log_map<> lie;
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity();
  a.topLeftCorner<3, 3>() = 2. * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  a(0, 3) = 1.;
  const double error = (lie.exp(lie.log(a)) - a).norm();
  std::cout << "exp(log(A)) - A = " << error << std::endl;
  return error < 1e-12 ? 0 : 1;
}
