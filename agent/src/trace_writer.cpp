#include "gaitforge/agent/trace_writer.hpp"

#include <fmt/format.h>

namespace gaitforge::agent {
namespace {

void cell(std::string& line, double value) { fmt::format_to(std::back_inserter(line), ",{:.6g}", value); }

void xyz_cells(std::string& line, const std::optional<Eigen::Vector3d>& value) {
  if (!value) {
    line += ",,,";
    return;
  }
  for (int i = 0; i < 3; ++i) cell(line, (*value)[i]);
}

void cell(std::string& line, const std::optional<double>& value) {
  if (value) {
    cell(line, *value);
  } else {
    line += ',';
  }
}

void xy_cells(std::string& line, const std::optional<Eigen::Vector2d>& value) {
  cell(line, value ? std::optional<double>(value->x()) : std::nullopt);
  cell(line, value ? std::optional<double>(value->y()) : std::nullopt);
}

}  // namespace

Expected<TraceWriter> TraceWriter::open(const std::filesystem::path& path, int robot_type) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Error{fmt::format("{}: cannot write the trace file", path.string())};
  TraceWriter writer(path, std::move(out), robot_type);
  std::string header =
      "sim_time_s,trial_time_s,phase,gt_time_s,torso_x_m,torso_y_m,torso_z_m,torso_roll_deg,"
      "torso_pitch_deg,torso_heading_deg,com_x_m,com_y_m,com_z_m,lfoot_x_m,lfoot_y_m,lfoot_z_m,"
      "rfoot_x_m,rfoot_y_m,rfoot_z_m,ball_x_m,ball_y_m,ball_z_m,gyro_x_deg_s,gyro_y_deg_s,gyro_z_deg_s,"
      "lfoot_yaw_deg,rfoot_yaw_deg,lfoot_force_n,rfoot_force_n,cop_x_m,cop_y_m,zmp_x_m,zmp_y_m,support_margin_m";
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
  const RobotPose* robot = row.has_truth && row.truth.robot ? &*row.truth.robot : nullptr;
  if (row.has_truth) {
    cell(line_, row.truth.game_time_s);
  } else {
    line_ += ',';
  }
  if (robot != nullptr) {
    xyz_cells(line_, robot->torso_m);
    cell(line_, roll_deg(robot->torso_rotation));
    cell(line_, pitch_deg(robot->torso_rotation));
    cell(line_, heading_deg(robot->torso_rotation));
    xyz_cells(line_, robot->centre_of_mass_m);
    xyz_cells(line_, robot->l_foot_m);
    xyz_cells(line_, robot->r_foot_m);
  } else {
    line_ += ",,,,,,,,,,,,,,,";
  }
  xyz_cells(line_, row.has_truth ? row.truth.ball_m : std::nullopt);
  for (int i = 0; i < 3; ++i) cell(line_, row.gyro_deg_s[i]);
  cell(line_, row.support.l_foot_yaw_deg);
  cell(line_, row.support.r_foot_yaw_deg);
  cell(line_, row.support.l_foot_force_n);
  cell(line_, row.support.r_foot_force_n);
  xy_cells(line_, row.support.centre_of_pressure_m);
  xy_cells(line_, row.zmp_m);
  cell(line_, row.support_margin_m);
  for (const nao::JointSpec& spec : nao::joints_of_type(robot_type_)) {
    const int i = nao::index(spec.id);
    if (row.target_deg) {
      cell(line_, (*row.target_deg)[i]);
    } else {
      line_ += ',';
    }
    cell(line_, row.measured_deg[i]);
    cell(line_, row.velocity_rad_s[i]);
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
