// geometry_msgs -> navigation plain types (see navigation_messages.hpp).
#include "drift_seakeeping/ros/navigation_messages.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace drift_seakeeping {
namespace ros_interface {

ros::Time stampOrReceipt(const ros::Time& stamp) { return stamp.isZero() ? ros::Time::now() : stamp; }

ros::Time notInTheFuture(const ros::Time& stamp, const ros::Time& now, const std::string& field) {
  if (stamp > now + kMaxStampLead) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(3) << field << ": " << stamp.toSec() << " s is " << (stamp - now).toSec()
        << " s in the future (receipt time " << now.toSec() << " s, at most " << kMaxStampLead.toSec()
        << " s ahead is accepted)";
    throw std::invalid_argument(out.str());
  }
  return stamp;
}

void requireFrameId(const std::string& frame_id, const std::string& field) {
  if (frame_id.empty()) throw std::invalid_argument(field + ": empty frame id");
}

Eigen::Vector3d vectorOf(const geometry_msgs::Vector3& v, const std::string& field) {
  requireFinite(v.x, field + ".x");
  requireFinite(v.y, field + ".y");
  requireFinite(v.z, field + ".z");
  return Eigen::Vector3d(v.x, v.y, v.z);
}

Eigen::Quaterniond rotationOf(const geometry_msgs::Quaternion& q, const std::string& field) {
  return unitQuaternion(q.x, q.y, q.z, q.w, field);
}

Twist twistOf(const geometry_msgs::Twist& twist, const std::string& field) {
  Twist out;
  out.linear = vectorOf(twist.linear, field + ".linear");
  out.angular = vectorOf(twist.angular, field + ".angular");
  return out;
}

RigidTransform rigidTransformOf(const geometry_msgs::Transform& transform, const std::string& field) {
  RigidTransform out;
  out.rotation = rotationOf(transform.rotation, field + " (transform rotation)");
  out.translation = vectorOf(transform.translation, field + " (transform translation)");
  return out;
}

void judgeInputAges(const InputAges& ages, double max_age, const std::string& source,
                    std::vector<std::string>& errors, std::vector<std::string>& warnings) {
  if (ages.velocity < -kMaxStampLead.toSec() || ages.heading < -kMaxStampLead.toSec())
    errors.push_back("input stamped in the future: velocity age " + secondsText(ages.velocity) + " s, heading age " +
                     secondsText(ages.heading) + " s (clock jumped back?)");
  if (ages.velocity > max_age)
    warnings.push_back("stale input: the " + source + " velocity is " + secondsText(ages.velocity) +
                       " s old (max_input_age " + secondsText(max_age) + " s)");
  if (ages.heading > max_age && ages.separate_heading)
    warnings.push_back("stale input: the heading is " + secondsText(ages.heading) + " s old (max_input_age " +
                       secondsText(max_age) + " s)");
}

std::string secondsText(double seconds) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << seconds;
  return out.str();
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
