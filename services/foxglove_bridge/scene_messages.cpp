#include "scene_messages.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace ddsbot::bridge {

using nlohmann::json;

namespace {

json time_of(std::int64_t stamp_ns) {
  const std::int64_t ns = stamp_ns < 0 ? 0 : stamp_ns;
  return {{"sec", ns / 1'000'000'000}, {"nsec", ns % 1'000'000'000}};
}

json vector3(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }

// A rotation about z by `yaw_rad`, as a quaternion.
json yaw(double yaw_rad) {
  return {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw_rad / 2)}, {"w", std::cos(yaw_rad / 2)}};
}

// A rotation about x by 90 degrees: a cylinder's axis (z) along y, as a wheel's.
json wheel_axis() {
  const double h = std::sqrt(0.5);
  return {{"x", h}, {"y", 0.0}, {"z", 0.0}, {"w", h}};
}

json color(double r, double g, double b, double a) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }

json object_schema(json properties) { return {{"type", "object"}, {"properties", std::move(properties)}}; }

json time_schema() { return object_schema({{"sec", {{"type", "integer"}}}, {"nsec", {{"type", "integer"}}}}); }
json vector3_schema() {
  return object_schema({{"x", {{"type", "number"}}}, {"y", {{"type", "number"}}}, {"z", {{"type", "number"}}}});
}
json quaternion_schema() {
  return object_schema({{"x", {{"type", "number"}}},
                        {"y", {{"type", "number"}}},
                        {"z", {{"type", "number"}}},
                        {"w", {{"type", "number"}}}});
}
json pose_schema() { return object_schema({{"position", vector3_schema()}, {"orientation", quaternion_schema()}}); }
json color_schema() {
  return object_schema({{"r", {{"type", "number"}}},
                        {"g", {{"type", "number"}}},
                        {"b", {{"type", "number"}}},
                        {"a", {{"type", "number"}}}});
}
json primitive_schema() {
  return object_schema({{"pose", pose_schema()}, {"size", vector3_schema()}, {"color", color_schema()}});
}

}  // namespace

const std::string& frame_transform_schema() {
  static const std::string text =
      json{{"title", kFrameTransformSchemaName},
           {"type", "object"},
           {"properties",
            {{"timestamp", time_schema()},
             {"parent_frame_id", {{"type", "string"}}},
             {"child_frame_id", {{"type", "string"}}},
             {"translation", vector3_schema()},
             {"rotation", quaternion_schema()}}}}
          .dump();
  return text;
}

const std::string& scene_update_schema() {
  static const std::string text =
      json{{"title", kSceneUpdateSchemaName},
           {"type", "object"},
           {"properties",
            {{"deletions", {{"type", "array"}}},
             {"entities",
              {{"type", "array"},
               {"items",
                object_schema({{"timestamp", time_schema()},
                               {"frame_id", {{"type", "string"}}},
                               {"id", {{"type", "string"}}},
                               {"lifetime", time_schema()},
                               {"frame_locked", {{"type", "boolean"}}},
                               {"cubes", {{"type", "array"}, {"items", primitive_schema()}}},
                               {"cylinders", {{"type", "array"}, {"items", primitive_schema()}}}})}}}}}}
          .dump();
  return text;
}

namespace {
// A JSON number as %.17g writes it (which gives every double back
// exactly), or null for what JSON has no number for, as nlohmann writes it.
void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char text[32];
  const int n = std::snprintf(text, sizeof text, "%.17g", v);
  out.append(text, static_cast<std::size_t>(n));
}
}  // namespace

std::string frame_transform(std::int64_t stamp_ns, const std::string& child, const PlanarPose& pose) {
  // Written out, not built as a json object: one goes out for every
  // odometry and ground-truth sample, thousands a second in lockstep, where
  // building and dumping the object took a tenth of the bridge's time (perf
  // record). The frames are the bridge's own names (kOdometryFrame,
  // kTruthFrame), which need no escaping.
  const std::int64_t ns = stamp_ns < 0 ? 0 : stamp_ns;
  std::string out = R"({"child_frame_id":")";
  out.reserve(256);
  out += child;
  out += R"(","parent_frame_id":")";
  out += kWorldFrame;
  out += R"(","rotation":{"w":)";
  append_number(out, std::cos(pose.phi_rad / 2));
  out += R"(,"x":0.0,"y":0.0,"z":)";
  append_number(out, std::sin(pose.phi_rad / 2));
  out += R"(},"timestamp":{"nsec":)";
  out += std::to_string(ns % 1'000'000'000);
  out += R"(,"sec":)";
  out += std::to_string(ns / 1'000'000'000);
  out += R"(},"translation":{"x":)";
  append_number(out, pose.x_m);
  out += R"(,"y":)";
  append_number(out, pose.y_m);
  out += R"(,"z":0.0}})";
  return out;
}

std::string scene_update(std::int64_t stamp_ns, const std::string& frame, const RobotOutline& robot,
                         bool truth) {
  const double r = robot.wheel_radius_m;
  const double half_base = robot.wheel_base_m / 2;
  const double alpha = truth ? 0.35 : 0.9;
  const json identity = yaw(0.0);
  json body{{"pose", {{"position", vector3(0.0, 0.0, r)}, {"orientation", identity}}},
            {"size", vector3(robot.wheel_base_m * 0.8, robot.wheel_base_m * 0.7, r)},
            {"color", truth ? color(0.2, 0.7, 0.3, alpha) : color(0.2, 0.4, 0.9, alpha)}};
  json wheels = json::array();
  for (const double side : {1.0, -1.0}) {
    wheels.push_back({{"pose", {{"position", vector3(0.0, side * half_base, r)}, {"orientation", wheel_axis()}}},
                      {"size", vector3(2 * r, 2 * r, r * 0.5)},
                      {"bottom_scale", 1.0},
                      {"top_scale", 1.0},
                      {"color", color(0.15, 0.15, 0.15, alpha)}});
  }
  json entity{{"timestamp", time_of(stamp_ns)},
              {"frame_id", frame},
              {"id", "robot-" + frame},
              {"lifetime", {{"sec", 0}, {"nsec", 0}}},
              {"frame_locked", true},
              {"metadata", json::array()},
              {"arrows", json::array()},
              {"cubes", json::array({body})},
              {"spheres", json::array()},
              {"cylinders", wheels},
              {"lines", json::array()},
              {"triangles", json::array()},
              {"texts", json::array()},
              {"models", json::array()}};
  return json{{"deletions", json::array()}, {"entities", json::array({entity})}}.dump();
}

}  // namespace ddsbot::bridge
