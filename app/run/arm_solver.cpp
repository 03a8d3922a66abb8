#include "app/run/arm_solver.hpp"

#include "robots/kinematics/model_yaml.hpp"

namespace ace::app {

namespace {

template <int Dof>
class ArmSolverT final : public ArmSolver {
 public:
  using Model = kinematics::Model<Dof>;

  Status build(const kinematics::ModelSpec& spec, const kinematics::BuildOptions& options,
               Nanos max_time) {
    if (Status s = model_.build(spec, options); !s) return s;
    ik::IkParams params = ik::IkParams::for_dof(Dof);
    params.max_iterations = 20;
    params.restart_after = 1000;  // warm starts only: a restart would jump the arm
    params.max_time = max_time;
    params.unreachable_m = 0.01;
    if (!ik_.configure(model_, params)) return Status::error("IK: the chain has the wrong size");
    return Status::ok();
  }

  int dof() const noexcept override { return Dof; }

  ik::IkResult solve(const Eigen::Isometry3d& target, const double* seed,
                     double* q_out) noexcept override {
    typename ik::ArmIk<Dof>::Config s, q;
    for (int i = 0; i < Dof; ++i) s[i] = seed[i];
    const ik::IkResult r = ik_.solve(target, s, q);
    if (r.status != ik::IkStatus::kInvalid) {
      for (int i = 0; i < Dof; ++i) q_out[i] = q[i];
    }
    return r;
  }

  bool fk(const double* q, Eigen::Isometry3d& out) noexcept override {
    typename Model::Config c(Dof);
    for (int i = 0; i < Dof; ++i) c[i] = q[i];
    if (!kinematics::forward_kinematics(model_, data_, c)) return false;
    out.linear() = data_.tip_rotation;
    out.translation() = data_.tip_position;
    return true;
  }

  bool joint_origins(const double* q, Eigen::Vector3d* out) noexcept override {
    typename Model::Config c(Dof);
    for (int i = 0; i < Dof; ++i) c[i] = q[i];
    if (!kinematics::jacobian(model_, data_, c, jacobian_)) return false;
    for (int i = 0; i < Dof; ++i) out[i] = data_.joint_origin[static_cast<std::size_t>(i)];
    out[Dof] = data_.tip_position;
    return true;
  }

  double lower(int i) const noexcept override { return model_.lower()[i]; }
  double upper(int i) const noexcept override { return model_.upper()[i]; }
  double velocity_limit(int i) const noexcept override { return model_.velocity_limit()[i]; }

 private:
  Model model_;
  kinematics::Data<Dof> data_;
  typename Model::Jacobian jacobian_;
  ik::ArmIk<Dof> ik_;
};

template <int Dof>
Status make(const kinematics::ModelSpec& spec, const kinematics::BuildOptions& options,
            Nanos max_time, std::unique_ptr<ArmSolver>& out) {
  auto solver = std::make_unique<ArmSolverT<Dof>>();
  if (Status s = solver->build(spec, options, max_time); !s) return s;
  out = std::move(solver);
  return Status::ok();
}

}  // namespace

Status make_arm_solver(const std::string& model_file, const std::string& tip, Nanos max_time,
                       std::unique_ptr<ArmSolver>& out) {
  kinematics::ModelSpec spec;
  if (Status s = kinematics::load_model_file(model_file, spec); !s) return s;
  kinematics::BuildOptions options;
  options.tip = tip;
  kinematics::Model<8> probe;
  if (Status s = probe.build(spec, options); !s) return std::move(s).context(model_file);
  Status s = Status::ok();
  switch (probe.dof()) {
    case 4:
      s = make<4>(spec, options, max_time, out);
      break;
    case 5:
      s = make<5>(spec, options, max_time, out);
      break;
    case 6:
      s = make<6>(spec, options, max_time, out);
      break;
    case 7:
      s = make<7>(spec, options, max_time, out);
      break;
    default:
      return Status::error(model_file + ": the arm chain has " + std::to_string(probe.dof()) +
                           " joints; IK handles 4 to 7");
  }
  return std::move(s).context(model_file);
}

}  // namespace ace::app
