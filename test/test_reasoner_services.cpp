// rostest: every service of the reasoner node through roscpp, with its error paths.
#include <gtest/gtest.h>
#include <ontological_planner/ActionType.h>
#include <ontological_planner/DetermineGoalRegion.h>
#include <ontological_planner/LoadScene.h>
#include <ontological_planner/ManipulationRegions.h>
#include <ontological_planner/ObjectClassification.h>
#include <ontological_planner/PrologFinish.h>
#include <ontological_planner/PrologNextSolution.h>
#include <ontological_planner/PrologQuery.h>
#include <ontological_planner/TaskKnowledge.h>
#include <ontological_planner/UpdateWorld.h>
#include <ontological_planner/ValidRegion.h>
#include "ontological_planner/ros_reasoner_client.h"
#include "ontological_planner/scene.h"

#include <ros/package.h>
#include <ros/ros.h>

#include <cstdlib>
#include <string>

using namespace ontological_planner;

namespace
{
template <typename Srv>
Srv call(const std::string& name, Srv srv)
{
  EXPECT_TRUE(ros::service::waitForService("/reasoner/" + name, ros::Duration(20.0))) << name;
  EXPECT_TRUE(ros::service::call("/reasoner/" + name, srv)) << name;
  return srv;
}

/** paper_room's initial world as the planner reads it (scene.yaml + URDFs), with the car at car_x. */
UpdateWorld paperRoom(double car_x)
{
  static const auto scene =
      core::loadScene(ros::package::getPath("ontological_planner") + "/scenes/paper_room/scene.yaml");
  auto world = scene.initialWorldFacts();
  for (auto& b : world.bodies)
    if (b.name == "car")
      b.x = car_x;
  UpdateWorld srv;
  srv.request = updateWorldRequest(world);
  return srv;
}

PrologQuery::Response open(const std::string& id, const std::string& query,
                           uint8_t mode = PrologQuery::Request::INCREMENTAL)
{
  PrologQuery q;
  q.request.id = id;
  q.request.query = query;
  q.request.mode = mode;
  return call("query", q).response;
}

PrologNextSolution::Response next(const std::string& id)
{
  PrologNextSolution n;
  n.request.id = id;
  return call("next_solution", n).response;
}

void finish(const std::string& id)
{
  PrologFinish f;
  f.request.id = id;
  call("finish", f);
}

class ReasonerServices : public ::testing::Test
{
protected:
  void SetUp() override { ASSERT_TRUE(call("update_world", paperRoom(1.2)).response.ok); }
};
}  // namespace

TEST_F(ReasonerServices, ObjectClassification)
{
  ObjectClassification srv;
  srv.request.object = "car";
  const auto res = call("object_classification", srv).response;
  ASSERT_TRUE(res.ok) << res.message;
  ASSERT_EQ(res.solutions.size(), 1u);
  EXPECT_EQ(res.solutions[0].object_type, "manipulatable");
  EXPECT_EQ(res.solutions[0].manip_type, "constrained");

  ObjectClassification fixed;
  fixed.request.object_type = "fixed";
  EXPECT_EQ(call("object_classification", fixed).response.solutions.size(), 4u);
}

TEST_F(ReasonerServices, UnknownObjectIsAnErrorNamingIt)
{
  ObjectClassification srv;
  srv.request.object = "ufo";
  const auto res = call("object_classification", srv).response;
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.message.find("ufo"), std::string::npos) << res.message;
}

TEST_F(ReasonerServices, ActionType)
{
  ActionType srv;
  srv.request.object = "car";
  const auto res = call("action_type", srv).response;
  ASSERT_TRUE(res.ok) << res.message;
  ASSERT_EQ(res.solutions.size(), 2u);
  for (const auto& s : res.solutions)
    EXPECT_EQ(s.action, "push");
}

TEST_F(ReasonerServices, DetermineGoalRegionFollowsUpdates)
{
  EXPECT_EQ(call("determine_goal_region", DetermineGoalRegion()).response.objects, std::vector<std::string>{"car"});
  ASSERT_TRUE(call("update_world", paperRoom(0.2)).response.ok);
  EXPECT_EQ(call("determine_goal_region", DetermineGoalRegion()).response.objects, std::vector<std::string>{"null"});
}

TEST_F(ReasonerServices, ValidRegion)
{
  ASSERT_TRUE(call("update_world", paperRoom(2.4)).response.ok);
  ValidRegion srv;
  srv.request.valid = "false";
  const auto res = call("valid_region", srv).response;
  ASSERT_TRUE(res.ok) << res.message;
  ASSERT_EQ(res.solutions.size(), 1u);
  EXPECT_EQ(res.solutions[0].element, "car_front");

  ValidRegion bad;
  bad.request.valid = "maybe";
  EXPECT_FALSE(call("valid_region", bad).response.ok);
}

TEST_F(ReasonerServices, RegionsAndTask)
{
  const auto regions = call("manipulation_regions", ManipulationRegions()).response;
  ASSERT_TRUE(regions.ok) << regions.message;
  EXPECT_EQ(regions.regions.size(), 2u);
  const auto task = call("task_knowledge", TaskKnowledge()).response;
  ASSERT_TRUE(task.ok) << task.message;
  EXPECT_EQ(task.robot, "robot");
  EXPECT_DOUBLE_EQ(task.goal_radius, 0.35);
}

TEST_F(ReasonerServices, BadUpdateIsRejectedAndLosesNothing)
{
  auto update = paperRoom(0.2);
  update.request.bodies[1].half_x = -1.0;
  const auto res = call("update_world", update).response;
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.message.find("car"), std::string::npos) << res.message;
  EXPECT_EQ(call("determine_goal_region", DetermineGoalRegion()).response.objects, std::vector<std::string>{"car"});
}

TEST_F(ReasonerServices, LoadSceneErrorsNameTheFile)
{
  LoadScene srv;
  srv.request.owl_file = "/no/such/scene.owl";
  auto res = call("load_scene", srv).response;
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.message.find("/no/such/scene.owl"), std::string::npos) << res.message;
  srv.request.owl_file = ros::package::getPath("ontological_planner") + "/scenes/paper_room/paper_room.owl";
  res = call("load_scene", srv).response;
  EXPECT_TRUE(res.ok) << res.message;
  EXPECT_EQ(res.scene, "paper_room");
}

TEST_F(ReasonerServices, GenericAllSolutions)
{
  const auto q = open("all-1", "object_classification(O, fixed, M)", PrologQuery::Request::ALL_SOLUTIONS);
  ASSERT_TRUE(q.ok) << q.message;
  int count = 0;
  while (next("all-1").status == PrologNextSolution::Response::OK)
    ++count;
  EXPECT_EQ(count, 4);
  finish("all-1");
}

TEST_F(ReasonerServices, DoublesAndUtf8RoundTrip)
{
  ASSERT_TRUE(open("num", "X is 0.1 + 0.2, S = \"Grüße ✓\"").ok);
  const auto n = next("num");
  ASSERT_EQ(n.status, PrologNextSolution::Response::OK);
  EXPECT_NE(n.solution.find("0.30000000000000004"), std::string::npos) << n.solution;
  EXPECT_NE(n.solution.find("Grüße ✓"), std::string::npos) << n.solution;
  finish("num");
}

TEST_F(ReasonerServices, SyntaxErrorAtQueryTime)
{
  const auto q = open("syntax", "object_classification(car, T");
  EXPECT_FALSE(q.ok);
  EXPECT_NE(q.message.find("syntax error"), std::string::npos) << q.message;
  EXPECT_EQ(next("syntax").status, PrologNextSolution::Response::WRONG_ID);
}

TEST_F(ReasonerServices, UnsafeGoalsRefused)
{
  for (const char* goal : {"shell('touch /tmp/op_pwned')", "halt", "open('/tmp/x', write, S)", "world_state:clear_world",
                           "tcp_connect(localhost:80, S, [])", "consult('/etc/passwd')"})
  {
    const auto q = open(std::string("unsafe-") + goal, goal);
    EXPECT_FALSE(q.ok) << goal;
    EXPECT_NE(q.message.find("refused"), std::string::npos) << goal << ": " << q.message;
  }
  EXPECT_TRUE(call("task_knowledge", TaskKnowledge()).response.ok);  // still alive
}

// The reliability issue's queries, through the node: each is answered within the time limit (0.5 s in
// reasoner_services.test) + 1 s, in both modes, and none changes what the reasoner answers.
TEST_F(ReasonerServices, HostileQueriesAreAnsweredAndChangeNothing)
{
  const char* hostile[] = {"catch((repeat, fail), _, true)",
                           "catch((repeat, fail), _, true), repeat, fail",
                           "format(atom(A), (\"~p\";B))",
                           "manipulation:clear_world",
                           "manipulation:replace_world(world([], goal(0, 0), physics(0, 0)))",
                           "user:qs_set_option(query_time_limit, 30.0)",
                           "user:qs_open_count(N)",
                           "X is 2**100000000",
                           "",
                           "end_of_file"};
  int id = 0;
  for (const char* goal : hostile)
    for (const uint8_t mode : {PrologQuery::Request::ALL_SOLUTIONS, PrologQuery::Request::INCREMENTAL})
    {
      const std::string qid = "hostile-" + std::to_string(id++);
      const ros::WallTime start = ros::WallTime::now();
      const auto q = open(qid, goal, mode);
      if (q.ok)
      {
        const auto n = next(qid);
        EXPECT_NE(n.status, PrologNextSolution::Response::OK) << goal << ": " << n.solution;
        finish(qid);
      }
      EXPECT_LT((ros::WallTime::now() - start).toSec(), 1.5) << goal;
    }
  DetermineGoalRegion goal_region;
  const auto occupants = call("determine_goal_region", goal_region).response;
  ASSERT_TRUE(occupants.ok) << occupants.message;
  EXPECT_EQ(occupants.objects, std::vector<std::string>{"car"});
  ObjectClassification car;
  car.request.object = "car";
  const auto classes = call("object_classification", car).response;
  ASSERT_EQ(classes.solutions.size(), 1u);
  EXPECT_EQ(classes.solutions[0].object_type, "manipulatable");
  ASSERT_TRUE(open("limit-still-holds", "repeat, fail").ok);
  EXPECT_NE(next("limit-still-holds").solution.find("time limit of 0.5 s"), std::string::npos);
}

TEST_F(ReasonerServices, EmptyQuerySaysSo)
{
  const auto q = open("empty", "   ");
  EXPECT_FALSE(q.ok);
  EXPECT_NE(q.message.find("empty query"), std::string::npos) << q.message;
}

TEST_F(ReasonerServices, OversizedQueryRefusedWithoutEcho)
{
  const auto q = open("huge", "X = '" + std::string(300000, 'a') + "'");
  EXPECT_FALSE(q.ok);
  EXPECT_NE(q.message.find("max_query_length"), std::string::npos) << q.message.substr(0, 200);
  EXPECT_LT(q.message.size(), 300u);
}

TEST_F(ReasonerServices, RunawayGoalIsStopped)
{
  const ros::WallTime start = ros::WallTime::now();
  ASSERT_TRUE(open("runaway", "repeat, fail").ok);
  const auto n = next("runaway");
  EXPECT_EQ(n.status, PrologNextSolution::Response::QUERY_FAILED);
  EXPECT_NE(n.solution.find("time limit"), std::string::npos) << n.solution;
  EXPECT_LT((ros::WallTime::now() - start).toSec(), 5.0);
  finish("runaway");
  const auto all = open("runaway-all", "repeat, fail", PrologQuery::Request::ALL_SOLUTIONS);
  EXPECT_FALSE(all.ok);
  EXPECT_NE(all.message.find("time limit"), std::string::npos) << all.message;
}

TEST_F(ReasonerServices, SixtyFourIncrementalQueriesAtOnce)
{
  for (int i = 0; i < 64; ++i)
    ASSERT_TRUE(open("many-" + std::to_string(i), "between(1, 3, X)").ok) << i;
  for (int round = 1; round <= 3; ++round)
    for (int i = 0; i < 64; ++i)
    {
      const auto n = next("many-" + std::to_string(i));
      ASSERT_EQ(n.status, PrologNextSolution::Response::OK);
      EXPECT_EQ(n.solution, "{\"X\":" + std::to_string(round) + "}");
    }
  EXPECT_EQ(next("many-0").status, PrologNextSolution::Response::NO_SOLUTION);
  finish("*");
  EXPECT_EQ(next("many-1").status, PrologNextSolution::Response::WRONG_ID);
}

TEST_F(ReasonerServices, DuplicateAndUnknownIds)
{
  ASSERT_TRUE(open("dup", "true").ok);
  EXPECT_FALSE(open("dup", "true").ok);
  finish("dup");
  EXPECT_EQ(next("never-opened").status, PrologNextSolution::Response::WRONG_ID);
  PrologQuery bad_mode;
  bad_mode.request.id = "mode";
  bad_mode.request.query = "true";
  bad_mode.request.mode = 7;
  EXPECT_FALSE(call("query", bad_mode).response.ok);
}

TEST_F(ReasonerServices, IdleQueriesAreReaped)
{
  ASSERT_TRUE(open("idle", "member(X, [a, b])").ok);
  ros::WallDuration(2.0).sleep();  // idle_timeout is 1 s in reasoner_services.test
  EXPECT_EQ(next("idle").status, PrologNextSolution::Response::WRONG_ID);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_reasoner_services");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
