#include "qe_state.hpp"

#include "specquad/core/errors.hpp"

namespace specquad::qe {
namespace {

using store::Json;

Eigen::VectorXd read_vector(const store::StateReader& ops, const std::string& name) {
  try {
    return store::npy_to_vector<double>(ops.read_array(name));
  } catch (const InvalidInput& e) {
    throw InvalidInput(ops.dir().string() + "/" + name + ".npy: " + e.what());
  }
}

/// The solver that produced `r`: the constrained solver's name, or the eigen mode's method.
std::string solver_used(const QeResult& r) {
  return r.mode == Mode::Eigen ? "shift-invert-ldlt" : solver_name(r.solver);
}

}  // namespace

QeProblem read_ops_state(const store::StateReader& ops, std::optional<double> lambda) {
  if (ops.stage() != "build-operators")
    throw InvalidInput(ops.dir().string() + ": is a " + ops.stage() +
                       " state, expected build-operators");
  QeProblem p;
  p.L = ops.read_csr("L");
  p.W = ops.read_csr("W");
  p.mass = read_vector(ops, "mass");
  p.B = ops.read_csr("B");
  p.C = read_vector(ops, "C");
  if (lambda) {
    p.lambda = *lambda;
  } else {
    const Json& m = ops.metrics();
    if (!m.contains("lambda") || !m["lambda"].is_number())
      throw InvalidInput(ops.dir().string() +
                         "/manifest.json: metrics.lambda is missing; pass --lambda");
    p.lambda = m["lambda"].get<double>();
  }
  return p;
}

Json parameters_json(const QeOptions& o, std::optional<double> lambda) {
  return Json{{"lambda", lambda ? Json(*lambda) : Json(nullptr)},
              {"solver", solver_name(o.solver)},
              {"mode", mode_name(o.mode)},
              {"tolerance", o.tolerance},
              {"max_iterations", o.max_iterations}};
}

void write_qe_state(const QeResult& r, const QeProblem& p, const store::StateReader& ops,
                    store::StateWriter& state) {
  state.write_array("f", store::matrix_to_npy<double>(r.f));
  const Json& upstream = ops.metrics();
  Json& m = state.metrics();
  m["lambda"] = p.lambda;
  m["solver"] = solver_used(r);
  m["mode"] = mode_name(r.mode);
  m["n_vertices"] = r.f.size();
  m["n_constraints"] = upstream.value("n_constraints", static_cast<std::int64_t>(p.B.rows()));
  m["n_dropped_constraints"] = upstream.value("n_dropped_constraints", std::int64_t{0});
  m["energy"] = r.energy;
  m["constraint_residual_max"] = r.constraint_residual_max;
  m["assemble_seconds"] = r.assemble_seconds;
  m["factor_seconds"] = r.factor_seconds;
  m["solve_seconds"] = r.solve_seconds;
  m["factor_nnz"] = r.factor_nnz;
  m["factor_ordering"] = r.ordering;
  m["rcond"] = r.rcond;
  m["iterations"] = r.iterations;
  m["n_components"] = r.n_components;
  m["n_eigen_components"] = r.n_eigen_components;
  if (r.n_eigen_components > 0) {
    m["eigenvalue"] = r.eigenvalue;
    m["eigen_cluster_size"] = r.n_cluster;
  }
  if (r.mode == Mode::Constrained && r.solver == Solver::AugmentedCholmod) {
    m["penalty"] = r.penalty;
    m["n_deflated"] = r.n_deflated;
  }
  m["blas"] = r.blas;
}

}  // namespace specquad::qe
