#include "gaitforge/agent/trace_writer.hpp"

#include <fmt/format.h>

namespace gaitforge::agent {
namespace {

void cell(std::string& line, double value) { fmt::format_to(std::back_inserter(line), ",{:.6g}", value); }

void cells(std::string& line, const std::optional<Eigen::Vector3d>& value) {
  if (!value) {
    line += ",,,";
    return;
  }
  for (int i = 0; i < 3; ++i) cell(line, (*value)[i]);
}

}  // namespace

Expected<TraceWriter> TraceWriter::open(const std::filesystem::path& path, int robot_type) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Error{fmt::format("{}: cannot write the trace file", path.string())};
  TraceWriter writer(path, std::move(out), robot_type);
  std::string header =
      "sim_time_s,trial_time_s,phase,gt_time_s,torso_x_m,torso_y_m,torso_z_m,torso_roll_deg,"
      "torso_pitch_deg,torso_heading_deg,com_x_m,com_y_m,com_z_m,lfoot_x_m,lfoot_y_m,lfoot_z_m,"
      "rfoot_x_m,rfoot_y_m,rfoot_z_m,ball_x_m,ball_y_m,ball_z_m,gyro_x_deg_s,gyro_y_deg_s,gyro_z_deg_s";
  for (const nao::JointSpec& spec : nao::joints_of_type(robot_type)) {
    fmt::format_to(std::back_inserter(header), ",target_{0}_deg,measured_{0}_deg,velocity_{1}_rad_s",
                   spec.perceptor, spec.effector);
  }
  writer.out_ << header << '\n';
  return writer;
}

TraceWriter::TraceWriter(std::filesystem::path path, std::ofstream out, int robot_type)
    : path_(std::move(path)), out_(std::move(out)), robot_type_(robot_type) {}

void TraceWriter::write(const TraceRow& row) {
  line_.clear();
  fmt::format_to(std::back_inserter(line_), "{:.2f},{:.2f},{}", row.sim_time_s, row.trial_time_s, row.phase);
  const RobotPose* robot = row.truth != nullptr && row.truth->robot ? &*row.truth->robot : nullptr;
  if (row.truth != nullptr) {
    cell(line_, row.truth->game_time_s);
  } else {
    line_ += ',';
  }
  if (robot != nullptr) {
    cells(line_, robot->torso_m);
    cell(line_, roll_deg(robot->torso_rotation));
    cell(line_, pitch_deg(robot->torso_rotation));
    cell(line_, heading_deg(robot->torso_rotation));
    cells(line_, robot->centre_of_mass_m);
    cells(line_, robot->l_foot_m);
    cells(line_, robot->r_foot_m);
  } else {
    line_ += ",,,,,,,,,,,,,,,";
  }
  cells(line_, row.truth != nullptr ? row.truth->ball_m : std::nullopt);
  for (int i = 0; i < 3; ++i) cell(line_, row.gyro_deg_s[i]);
  for (const nao::JointSpec& spec : nao::joints_of_type(robot_type_)) {
    const int i = nao::index(spec.id);
    for (const auto* values : {row.target_deg, row.measured_deg, row.velocity_rad_s}) {
      if (values != nullptr) {
        cell(line_, (*values)[i]);
      } else {
        line_ += ',';
      }
    }
  }
  line_ += '\n';
  out_ << line_;
}

Status TraceWriter::close() {
  out_.flush();
  if (!out_) return Error{fmt::format("{}: writing the trace failed", path_.string())};
  out_.close();
  return success();
}

}  // namespace gaitforge::agent
