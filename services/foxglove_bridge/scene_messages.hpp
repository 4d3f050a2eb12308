// What Foxglove's 3D panel draws, as its own JSON messages: the robot's
// frames (world -> base_link from odometry, world -> truth from the plant's
// ground truth) as foxglove.FrameTransform, and the robot's outline and
// wheels as foxglove.SceneUpdate, with the JSON schemas the channels
// advertise. Pure: values in, text out.
#pragma once

#include <cstdint>
#include <string>

namespace ddsbot::bridge {

inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kOdometryFrame = "base_link";
inline constexpr const char* kTruthFrame = "truth";

inline constexpr const char* kFrameTransformSchemaName = "foxglove.FrameTransform";
inline constexpr const char* kSceneUpdateSchemaName = "foxglove.SceneUpdate";
// The JSON schemas of the two (the fields this bridge fills, as Foxglove's
// schemas define them).
const std::string& frame_transform_schema();
const std::string& scene_update_schema();

struct PlanarPose {
  double x_m = 0, y_m = 0, phi_rad = 0;
};

// `child` at `pose` in the world frame, at message time `stamp_ns`.
std::string frame_transform(std::int64_t stamp_ns, const std::string& child, const PlanarPose& pose);

struct RobotOutline {
  double wheel_radius_m = 0;
  double wheel_base_m = 0;  // between the wheels' contact points
};

// The robot drawn in `frame`: a body between the wheels and the two wheels;
// `truth` draws it translucent, as the plant's robot beside the estimate.
std::string scene_update(std::int64_t stamp_ns, const std::string& frame, const RobotOutline& robot,
                         bool truth);

}  // namespace ddsbot::bridge
