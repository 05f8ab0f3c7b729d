// ns per call of the Lie-algebra core: log, exp, adjoint, metric, lower
// bound, point-to-orbit distance (k = 1, 2, 3).
#include <CGAL/Symmetry_detection.h>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef SD::Symmetry_traits_3<> Traits;
typedef Traits::Log_vector Log_vector;

namespace {

std::vector<Eigen::Matrix4d> random_similarities(std::size_t n)
{
  std::mt19937_64 gen(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Matrix4d> out;
  // one draw per statement, so that every compiler draws the same (the
  // order of a call's arguments or an operator's operands is unspecified)
  auto vector = [&] {
    const double z = u(gen), y = u(gen), x = u(gen);
    return Eigen::Vector3d(x, y, z);
  };
  for(std::size_t i = 0; i < n; ++i) {
    Eigen::Matrix4d a = Eigen::Matrix4d::Identity();
    const Eigen::Vector3d axis = vector().normalized();
    const double angle = M_PI * (0.5 + 0.5 * u(gen));
    a.topLeftCorner<3, 3>() = std::exp(0.5 * u(gen)) * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    a.topRightCorner<3, 1>() = vector() * 10.;
    out.push_back(a);
  }
  return out;
}

std::vector<Log_vector> random_logs(std::size_t n)
{
  const SD::Sim3_log_map<> lie;
  std::vector<Log_vector> out;
  for(const Eigen::Matrix4d& a : random_similarities(n))
    out.push_back(lie.log(a));
  return out;
}

void BM_Sim3_log(benchmark::State& state)
{
  const SD::Sim3_log_map<> lie;
  const std::vector<Eigen::Matrix4d> as = random_similarities(1024);
  std::size_t i = 0;
  for(auto _ : state)
    benchmark::DoNotOptimize(lie.log(as[i++ & 1023]));
}
BENCHMARK(BM_Sim3_log);

void BM_Sim3_exp(benchmark::State& state)
{
  const SD::Sim3_log_map<> lie;
  const std::vector<Log_vector> ls = random_logs(1024);
  std::size_t i = 0;
  for(auto _ : state)
    benchmark::DoNotOptimize(lie.exp(ls[i++ & 1023]));
}
BENCHMARK(BM_Sim3_exp);

void BM_Euler_angle_log(benchmark::State& state)
{
  const SD::Euler_angle_map<> map;
  const std::vector<Eigen::Matrix4d> as = random_similarities(1024);
  std::size_t i = 0;
  for(auto _ : state)
    benchmark::DoNotOptimize(map.log(as[i++ & 1023]));
}
BENCHMARK(BM_Euler_angle_log);

void BM_Adjoint(benchmark::State& state)
{
  const std::vector<Eigen::Matrix4d> as = random_similarities(1024);
  const std::vector<Log_vector> ls = random_logs(1024);
  std::size_t i = 0;
  for(auto _ : state) {
    benchmark::DoNotOptimize(SD::adjoint(as[i & 1023], ls[(i + 1) & 1023]));
    ++i;
  }
}
BENCHMARK(BM_Adjoint);

template <class Metric>
void BM_Distance(benchmark::State& state)
{
  const Metric metric;
  const std::vector<Log_vector> ls = random_logs(1024);
  std::size_t i = 0;
  for(auto _ : state) {
    benchmark::DoNotOptimize(metric.inverse_aware_distance(ls[i & 1023], ls[(i + 7) & 1023]));
    ++i;
  }
}
BENCHMARK_TEMPLATE(BM_Distance, SD::Adjoint_invariant_metric<>);
BENCHMARK_TEMPLATE(BM_Distance, SD::Weighted_euclidean_metric<>);

void BM_Norm(benchmark::State& state)
{
  const SD::Adjoint_invariant_metric<> metric;
  const std::vector<Log_vector> ls = random_logs(1024);
  std::size_t i = 0;
  for(auto _ : state)
    benchmark::DoNotOptimize(metric.norm(ls[i++ & 1023]));
}
BENCHMARK(BM_Norm);

void BM_Lower_bound(benchmark::State& state)
{
  const SD::Adjoint_invariant_metric<> metric;
  const std::vector<Log_vector> ls = random_logs(1024);
  std::size_t i = 0;
  for(auto _ : state)
    benchmark::DoNotOptimize(metric.lower_bound(ls[i++ & 1023]));
}
BENCHMARK(BM_Lower_bound);

template <class Metric>
void BM_Orbit_distance(benchmark::State& state)
{
  const Metric metric;
  const int k = static_cast<int>(state.range(0));
  const std::vector<Log_vector> ls = random_logs(1024);
  std::vector<Traits::Orbit_basis> bases;
  for(int b = 0; b < 64; ++b) {
    Traits::Orbit_basis g(7, k);
    for(int c = 0; c < k; ++c)
      g.col(c) = c == 0 ? ls[b] : Log_vector(Log_vector::Unit(3 + c) * 0.3); // rotation + translations
    bases.push_back(g);
  }
  std::size_t i = 0;
  for(auto _ : state) {
    benchmark::DoNotOptimize(metric.orbit_distance(ls[i & 1023], bases[i & 63]).distance);
    ++i;
  }
}
BENCHMARK_TEMPLATE(BM_Orbit_distance, SD::Adjoint_invariant_metric<>)->Arg(1)->Arg(2)->Arg(3);
BENCHMARK_TEMPLATE(BM_Orbit_distance, SD::Weighted_euclidean_metric<>)->Arg(1)->Arg(2)->Arg(3);

} // namespace

BENCHMARK_MAIN();
