#include "ontological_planner/scene.h"

#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

namespace ontological_planner::core
{
namespace
{
std::string directoryOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

[[noreturn]] void fail(const std::string& file, const std::string& element, const std::string& problem)
{
  throw SceneError(file + ": " + element + ": " + problem);
}

template <typename T>
T required(const YAML::Node& node, const std::string& key, const std::string& file, const std::string& element)
{
  const YAML::Node value = node[key];
  if (!value)
    fail(file, element, "missing '" + key + "'");
  try
  {
    return value.as<T>();
  }
  catch (const YAML::Exception&)
  {
    fail(file, element + "." + key, "has the wrong type");
  }
}

bool allFinite(const std::vector<double>& values)
{
  for (const double v : values)
    if (!std::isfinite(v))
      return false;
  return true;
}

/** Whether a URDF file has a <collision> element at all (urdfdom drops one whose geometry it cannot read). */
bool mentionsCollision(const std::string& file)
{
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("<collision") != std::string::npos;
}

void readPose(const YAML::Node& node, const std::string& file, const std::string& element, BodyModel& body)
{
  const auto pose = required<std::vector<double>>(node, "pose", file, element);
  if (pose.size() != 3 || !allFinite(pose))
    fail(file, element + ".pose", "must be [x, y, yaw] of finite numbers");
  body.x = pose[0];
  body.y = pose[1];
  body.yaw = pose[2];
}

/** Reads geometry, mass and anchoring of a one-link URDF (optionally fixed to a "world" link). */
void readUrdf(const std::string& file, BodyModel& body)
{
  if (!std::ifstream(file).good())
    fail(file, "body '" + body.name + "'", "URDF file not found");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
  if (!model)
    fail(file, "robot", "not a valid URDF");
  urdf::LinkConstSharedPtr link = model->getRoot();
  if (link && link->name == "world")
  {
    if (link->child_links.size() != 1 || !link->child_joints.front() ||
        link->child_joints.front()->type != urdf::Joint::FIXED)
      fail(file, "link 'world'", "must have exactly one child attached by a fixed joint");
    body.anchored = true;
    link = link->child_links.front();
  }
  if (!link)
    fail(file, "robot", "has no link");
  const std::string element = "link '" + link->name + "'";
  if (!link->collision || !link->collision->geometry)
    fail(file, element,
         mentionsCollision(file) ? "its <collision> geometry could not be read (urdfdom drops unknown or malformed "
                                   "geometry; box, sphere or cylinder expected)"
                                 : "has no collision geometry");
  const auto& geometry = *link->collision->geometry;
  switch (geometry.type)
  {
    case urdf::Geometry::BOX:
    {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      body.shape.type = Shape::Type::Box;
      body.shape.size_x = box.dim.x;
      body.shape.size_y = box.dim.y;
      body.shape.size_z = box.dim.z;
      if (!(box.dim.x > 0 && box.dim.y > 0 && box.dim.z > 0))
        fail(file, element, "box size must be positive");
      break;
    }
    case urdf::Geometry::SPHERE:
      body.shape.type = Shape::Type::Sphere;
      body.shape.radius = static_cast<const urdf::Sphere&>(geometry).radius;
      if (!(body.shape.radius > 0))
        fail(file, element, "sphere radius must be positive");
      break;
    case urdf::Geometry::CYLINDER:
    {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      body.shape.type = Shape::Type::Cylinder;
      body.shape.radius = cylinder.radius;
      body.shape.length = cylinder.length;
      if (!(cylinder.radius > 0 && cylinder.length > 0))
        fail(file, element, "cylinder radius and length must be positive");
      break;
    }
    default:
      fail(file, element, "unsupported geometry (box, sphere or cylinder expected)");
  }
  if (!link->inertial)
    fail(file, element, "has no <inertial> (mass missing)");
  body.mass = link->inertial->mass;
  if (!(body.mass > 0) || !std::isfinite(body.mass))
    fail(file, element, "mass must be a positive number");
}
}  // namespace

void Shape::halfExtents(double& hx, double& hy, double& hz) const
{
  switch (type)
  {
    case Type::Box:
      hx = size_x / 2;
      hy = size_y / 2;
      hz = size_z / 2;
      return;
    case Type::Sphere:
      hx = hy = hz = radius;
      return;
    case Type::Cylinder:
      hx = hy = radius;
      hz = length / 2;
      return;
  }
}

PlanarBox BodyModel::footprint() const
{
  double hx, hy, hz;
  shape.halfExtents(hx, hy, hz);
  return {0.0, 0.0, 0.0, hx, hy};
}

const BodyModel& Scene::body(const std::string& body_name) const
{
  for (const auto& b : bodies)
    if (b.name == body_name)
      return b;
  throw SceneError("scene '" + name + "' has no body '" + body_name + "'");
}

WorldFacts Scene::initialWorldFacts() const
{
  WorldFacts facts;
  for (const auto& b : bodies)
  {
    BodyFacts f;
    f.name = b.name;
    f.x = b.x;
    f.y = b.y;
    f.yaw = b.yaw;
    b.shape.halfExtents(f.half_x, f.half_y, f.half_z);
    f.mass = b.mass;
    f.anchored = b.anchored;
    facts.bodies.push_back(f);
  }
  facts.goal_x = goal_x;
  facts.goal_y = goal_y;
  facts.friction = physics.friction;
  facts.gravity = physics.gravity;
  facts.has_bounds = true;
  facts.x_min = x_min;
  facts.y_min = y_min;
  facts.x_max = x_max;
  facts.y_max = y_max;
  return facts;
}

namespace
{
YAML::Node readYaml(const std::string& file)
{
  try
  {
    return YAML::LoadFile(file);
  }
  catch (const YAML::BadFile&)
  {
    fail(file, "scene", "file not found");
  }
  catch (const YAML::Exception& e)
  {
    fail(file, "line " + std::to_string(e.mark.line + 1), std::string("YAML syntax error: ") + e.msg);
  }
}

/** A path of the scene file: absolute as it is, relative from the scene's directory. */
std::string relativeTo(const std::string& directory, const std::string& path)
{
  return !path.empty() && path.front() == '/' ? path : directory + "/" + path;
}

void readBounds(const YAML::Node& root, const std::string& file, Scene& scene)
{
  const YAML::Node bounds = root["bounds"];
  if (!bounds)
    fail(file, "scene", "missing 'bounds'");
  const auto xs = required<std::vector<double>>(bounds, "x", file, "bounds");
  const auto ys = required<std::vector<double>>(bounds, "y", file, "bounds");
  if (xs.size() != 2 || ys.size() != 2 || !allFinite(xs) || !allFinite(ys) || !(xs[0] < xs[1]) || !(ys[0] < ys[1]))
    fail(file, "bounds", "x and y must be [min, max] of finite numbers with min < max");
  scene.x_min = xs[0];
  scene.x_max = xs[1];
  scene.y_min = ys[0];
  scene.y_max = ys[1];
}

bool inBounds(const Scene& scene, double x, double y)
{
  return x >= scene.x_min && x <= scene.x_max && y >= scene.y_min && y <= scene.y_max;
}

void readPhysics(const YAML::Node& root, const std::string& file, Scene& scene)
{
  const YAML::Node physics = root["physics"];
  if (!physics)
    return;
  auto& p = scene.physics;
  for (const auto& [key, value] : {std::pair<const char*, double*>{"friction", &p.friction}, {"gravity", &p.gravity},
                                   {"step", &p.step}, {"cfm", &p.cfm}, {"erp", &p.erp},
                                   {"contact_friction", &p.contact_friction},
                                   {"robot_turn_torque", &p.robot_turn_torque}})
    if (physics[key])
      *value = required<double>(physics, key, file, "physics");
  if (physics["solver_iterations"])
    p.solver_iterations = required<int>(physics, "solver_iterations", file, "physics");
  if (!allFinite({p.friction, p.gravity, p.step, p.cfm, p.erp, p.contact_friction, p.robot_turn_torque}) ||
      !(p.friction >= 0) || !(p.gravity > 0) || !(p.step > 0) || !(p.cfm >= 0) || !(p.erp > 0 && p.erp <= 1) ||
      !(p.contact_friction >= 0) || !(p.robot_turn_torque > 0) || p.solver_iterations < 1)
    fail(file, "physics",
         "friction >= 0, gravity > 0, step > 0, cfm >= 0, 0 < erp <= 1, contact_friction >= 0, "
         "robot_turn_torque > 0 and solver_iterations >= 1 expected");
}

void readGoal(const YAML::Node& root, const std::string& file, Scene& scene)
{
  const YAML::Node node = root["goal"];
  std::vector<double> goal;
  std::string key = "goal";
  if (node && node.IsMap())  // an object at a target: {object: crate_1, position: [x, y], radius: r}
  {
    scene.goal_object = required<std::string>(node, "object", file, "goal");
    goal = required<std::vector<double>>(node, "position", file, "goal");
    key = "goal.position";
    scene.goal_object_radius = required<double>(node, "radius", file, "goal");
    if (!std::isfinite(scene.goal_object_radius) || !(scene.goal_object_radius > 0))
      fail(file, "goal.radius", "must be a positive number");
  }
  else
    goal = required<std::vector<double>>(root, "goal", file, "scene");
  if (goal.size() != 2 || !allFinite(goal))
    fail(file, key, "must be [x, y] of finite numbers");
  scene.goal_x = goal[0];
  scene.goal_y = goal[1];
  if (!inBounds(scene, scene.goal_x, scene.goal_y))
    fail(file, key, "outside the world bounds");
}

void readBodies(const YAML::Node& root, const std::string& file, Scene& scene)
{
  const YAML::Node bodies = root["bodies"];
  if (!bodies || !bodies.IsSequence() || bodies.size() == 0)
    fail(file, "scene", "'bodies' must be a non-empty list");
  std::set<std::string> names;
  for (size_t i = 0; i < bodies.size(); ++i)
  {
    const std::string element = "bodies[" + std::to_string(i) + "]";
    BodyModel body;
    body.name = required<std::string>(bodies[i], "name", file, element);
    const std::string named = "body '" + body.name + "'";
    if (!names.insert(body.name).second)
      fail(file, named, "appears twice");
    body.urdf_file = relativeTo(scene.directory, required<std::string>(bodies[i], "urdf", file, named));
    readPose(bodies[i], file, named, body);
    if (!inBounds(scene, body.x, body.y))
      fail(file, named, "pose outside the world bounds");
    readUrdf(body.urdf_file, body);
    scene.bodies.push_back(body);
  }
}
}  // namespace

Scene loadScene(const std::string& file)
{
  const YAML::Node root = readYaml(file);
  Scene scene;
  scene.file = file;
  scene.directory = directoryOf(file);
  scene.name = required<std::string>(root, "name", file, "scene");
  scene.owl_file = relativeTo(scene.directory, required<std::string>(root, "ontology", file, "scene"));
  if (!std::ifstream(scene.owl_file).good())
    fail(file, "ontology", "OWL file '" + scene.owl_file + "' not found");
  readBounds(root, file, scene);
  readPhysics(root, file, scene);
  readGoal(root, file, scene);
  readBodies(root, file, scene);
  if (!scene.goal_object.empty())
  {
    const auto it = std::find_if(scene.bodies.begin(), scene.bodies.end(),
                                 [&](const BodyModel& b) { return b.name == scene.goal_object; });
    if (it == scene.bodies.end())
      fail(file, "goal.object", "'" + scene.goal_object + "' is not a body of the scene");
    if (it->anchored)
      fail(file, "goal.object", "'" + scene.goal_object + "' is anchored: it can never be moved to the target");
  }
  for (const auto& body : scene.bodies)  // the robot could never stand on it (the radius is K's: the reasoner's)
    if (body.anchored && pointInBox(scene.goal_x, scene.goal_y, toWorld({body.x, body.y, body.yaw}, body.footprint())))
      fail(file, "goal", "inside the anchored body '" + body.name + "'");
  return scene;
}

}  // namespace ontological_planner::core
