// Benchmark (prints numbers, asserts nothing): round-trip latency of the reasoner over roscpp loopback.
//   rosrun ontological_planner reasoner_benchmark [calls]
// Measures a typed service (determine_goal_region) and query + next_solution + finish, p50/p99.
#include <ontological_planner/DetermineGoalRegion.h>
#include <ontological_planner/PrologFinish.h>
#include <ontological_planner/PrologNextSolution.h>
#include <ontological_planner/PrologQuery.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
struct Percentiles
{
  double p50_ms, p99_ms;
};

Percentiles percentiles(std::vector<double> samples)
{
  std::sort(samples.begin(), samples.end());
  const auto at = [&](double q) { return samples[static_cast<size_t>(q * static_cast<double>(samples.size() - 1))]; };
  return {at(0.50) * 1e3, at(0.99) * 1e3};
}

template <typename Call>
std::vector<double> measure(int calls, Call call)
{
  std::vector<double> samples;
  samples.reserve(static_cast<size_t>(calls));
  for (int i = 0; i < calls; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    if (!call(i))
    {
      std::fprintf(stderr, "call %d failed\n", i);
      std::exit(1);
    }
    samples.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return samples;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "reasoner_benchmark", ros::init_options::AnonymousName);
  ros::NodeHandle nh;
  const int calls = argc > 1 ? std::max(100, std::atoi(argv[1])) : 10000;
  for (const char* s : {"/reasoner/determine_goal_region", "/reasoner/query"})
    if (!ros::service::waitForService(s, ros::Duration(30.0)))
    {
      std::fprintf(stderr, "reasoner service %s not available\n", s);
      return 1;
    }
  auto typed = nh.serviceClient<ontological_planner::DetermineGoalRegion>("/reasoner/determine_goal_region", true);
  auto query = nh.serviceClient<ontological_planner::PrologQuery>("/reasoner/query", true);
  auto next = nh.serviceClient<ontological_planner::PrologNextSolution>("/reasoner/next_solution", true);
  auto finish = nh.serviceClient<ontological_planner::PrologFinish>("/reasoner/finish", true);

  const auto typed_samples = measure(calls, [&](int) {
    ontological_planner::DetermineGoalRegion srv;
    return typed.call(srv) && srv.response.ok;
  });
  const auto generic_samples = measure(calls, [&](int i) {
    ontological_planner::PrologQuery q;
    q.request.id = "bench-" + std::to_string(i);
    q.request.mode = ontological_planner::PrologQuery::Request::INCREMENTAL;
    q.request.query = "determine_goal_region(X)";
    ontological_planner::PrologNextSolution n;
    n.request.id = q.request.id;
    ontological_planner::PrologFinish f;
    f.request.id = q.request.id;
    return query.call(q) && q.response.ok && next.call(n) &&
           n.response.status == ontological_planner::PrologNextSolution::Response::OK && finish.call(f);
  });
  const auto t = percentiles(typed_samples);
  const auto g = percentiles(generic_samples);
  std::printf("calls per measurement: %d\n", calls);
  std::printf("typed determine_goal_region        p50 %.3f ms  p99 %.3f ms\n", t.p50_ms, t.p99_ms);
  std::printf("query+next_solution+finish         p50 %.3f ms  p99 %.3f ms\n", g.p50_ms, g.p99_ms);
  return 0;
}
