#include "cso/plant_family.h"

#include <stdexcept>

#include "core/input_error.h"
#include "pdss/sampling.h"

namespace ew::cso {

namespace {

void CheckChannel(long count, long index, const char* what) {
  if (index < 0 || index >= count)
    throw InputError(what, "an index in [0, " + std::to_string(count - 1) + "]",
                     std::to_string(index));
}

}  // namespace

std::function<double(double)> MassFunction(const model::StructuralModel& model,
                                           const std::string& parameter) {
  if (const auto* b = std::get_if<structure::BlockWithHoleSpec>(&model.spec)) {
    if (parameter != "Hy_percent") return {};
    // The solid area times depth and density: 756 (1 − Hx·Hy/10⁴) kg for Table 6-1, exact on
    // the mesh wherever the hole edges are grid lines (every sample), and continuous between.
    const double full = b->material.rho * b->depth * b->Lx * b->Ly, hx = b->Hx_percent / 100.0;
    return [full, hx](double hy) { return full * (1.0 - hx * hy / 100.0); };
  }
  return {};
}

PlantFamily TrueModelFamily(const model::StructuralModel& model, const std::string& parameter,
                            long output, long input) {
  if (std::string why = pdss::CheckParameterName(model, parameter); !why.empty())
    throw InputError("parameter", why, "\"" + parameter + "\"");
  CheckChannel(model::StructuralOutputs(model), output, "output");
  CheckChannel(model::StructuralInputs(model), input, "input");
  auto shared = std::make_shared<const model::StructuralModel>(model);
  const pdss::SampleIo io = pdss::SampleIoOf(model);
  PlantFamily f;
  f.name = "true model";
  f.parameter = parameter;
  f.mass = MassFunction(model, parameter);
  f.plant = [shared, io, parameter, output, input](double p) {
    const Eigen::VectorXd point = Eigen::VectorXd::Constant(1, p);
    pdss::CheckParameterPoint(*shared, {parameter}, point, parameter);
    std::string message;
    auto sample = pdss::SolveSample(*shared, {parameter}, point, &message);
    if (!sample) throw std::runtime_error("true model at " + parameter + " = " +
                                          std::to_string(p) + ": " + message);
    pdss::SampleSet set;
    set.names = {parameter};
    set.points = point.transpose();
    set.io = io;
    set.samples = {sample};
    return pdss::TrueModel(set, 0).Channel(output, input);
  };
  return f;
}

PlantFamily PdssModelFamily(const model::StructuralModel& model, const std::string& parameter,
                            const PdssFamilyOptions& options, long output, long input,
                            std::shared_ptr<const pdss::PdssModel>* fitted) {
  if (std::string why = pdss::CheckParameterName(model, parameter); !why.empty())
    throw InputError("parameter", why, "\"" + parameter + "\"");
  CheckChannel(model::StructuralOutputs(model), output, "output");
  CheckChannel(model::StructuralInputs(model), input, "input");
  const long n = static_cast<long>(options.samples.size());
  if (n < 2) throw InputError("pdss.samples", "at least 2 sample values", std::to_string(n));
  Eigen::MatrixXd points(n, 1);
  for (long k = 0; k < n; ++k) {
    points(k, 0) = options.samples[k];
    if (k > 0 && !(points(k, 0) > points(k - 1, 0)))
      throw InputError("pdss.samples[" + std::to_string(k) + "]",
                       "a value larger than the previous one (increasing samples)",
                       std::to_string(points(k, 0)));
    pdss::CheckParameterPoint(model, {parameter}, points.row(k).transpose(),
                              "pdss.samples[" + std::to_string(k) + "]");
  }
  if (options.order < 0 || options.order > 8)
    throw InputError("pdss.order", "an integer in [0, 8]", std::to_string(options.order));
  pdss::SamplingOptions so;
  so.threads = options.threads;
  pdss::SampleSet set = pdss::SampleStructure(model, {parameter}, points, so);
  if (!set.ok) throw std::runtime_error("PDSS local models: " + set.message);
  pdss::PdssOptions fo = options.fit;
  fo.max_order = options.order;
  if (std::string bad = fo.Validate(); !bad.empty()) throw InputError("pdss", bad);
  auto pm = std::make_shared<const pdss::PdssModel>(
      pdss::FitPdss(points, pdss::LocalModels(set, options.local), fo));
  if (fitted) *fitted = pm;
  PlantFamily f;
  f.name = "PDSS model (mo = " + std::to_string(options.order) + ")";
  f.parameter = parameter;
  f.mass = MassFunction(model, parameter);
  f.plant = [pm, output, input](double p) {
    return pm->Evaluate(Eigen::VectorXd::Constant(1, p)).Channel(output, input);
  };
  return f;
}

}  // namespace ew::cso
