// SPDX-License-Identifier: BSD-3-Clause
// Writes the FMU's modelDescription.xml (co-simulation; FMI 2.0 or 3.0, as fmu_config.hpp says)
// from the variable list of model.hpp / plant_model.hpp, i.e. from the field tables: no parameter
// is written down twice. The independent variable `time` follows the list (value reference
// vars.size(), fmi_common.hpp).
//   <name>_describe modelDescription.xml
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "fmu_config.hpp"
#ifdef NANFSMC_FMU_PLANT
#include "plant_model.hpp"
#else
#include "model.hpp"
#endif

namespace {
using namespace nanfsmc::fmu;

std::string xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}
std::string number(double x) {
  if (std::isinf(x)) return x > 0 ? "INF" : "-INF";
  if (std::isnan(x)) return "NaN";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
const char* causality(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    default: return "independent";
  }
}
const char* variability(const Variable& v) {
  if (v.causality == Causality::parameter) return "fixed";
  return v.type == Type::real && v.causality != Causality::output ? "continuous" : "discrete";
}
/// min / max where the model declares them.
std::string range(const Variable& v) {
  std::string r;
  if (std::isfinite(v.min)) r += " min=\"" + number(v.min) + "\"";
  if (std::isfinite(v.max)) r += " max=\"" + number(v.max) + "\"";
  return r;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s modelDescription.xml\n", argv[0]);
    return 2;
  }
  constexpr bool fmi3 = NANFSMC_FMI_VERSION == 3;
  // The Enumeration types: field -> (name, items).
  std::map<int, std::pair<std::string, std::vector<std::string>>> enum_types;
#ifdef NANFSMC_FMU_PLANT
  auto vars = plant_variables<config::Plant>(config::preset());
#else
  using C = config::Controller;
  auto vars = variables<C>(config::preset(), config::kOutputUnit, config::kCommandUnit);
  const auto& fields = table<Traits<C>::Channel>().fields();
  for (const auto& v : vars)
    if (v.type == Type::enumeration) enum_types[v.field] = {fields[std::size_t(v.field)].name, fields[std::size_t(v.field)].words};
#endif
  vars.push_back({"time", "simulation time", "s", Type::real, Causality::independent});
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<fmiModelDescription fmiVersion=\"" << (fmi3 ? "3.0" : "2.0") << "\" modelName=\"" << config::kModelIdentifier << "\" "
    << (fmi3 ? "instantiationToken" : "guid") << "=\"" << config::kGuid << "\"\n  description=\"" << xml(config::kDescription)
    << "\" generationTool=\"nanfsmc " << config::kVersion << "\" version=\"" << config::kVersion
    << "\"\n  variableNamingConvention=\"structured\"" << (fmi3 ? "" : " numberOfEventIndicators=\"0\"") << ">\n"
    << "  <CoSimulation modelIdentifier=\"" << config::kModelIdentifier << "\" canHandleVariableCommunicationStepSize=\"true\" "
    << (fmi3 ? "canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" hasEventMode=\"false\" providesIntermediateUpdate=\"false\""
             : "canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\"")
    << "/>\n";
  std::set<std::string> units;
  for (const auto& v : vars)
    if (!v.unit.empty()) units.insert(v.unit);
  if (!units.empty()) {
    o << "  <UnitDefinitions>\n";
    for (const auto& u : units) o << "    <Unit name=\"" << xml(u) << "\"/>\n";
    o << "  </UnitDefinitions>\n";
  }
  if (!enum_types.empty()) {
    o << "  <TypeDefinitions>\n";
    for (const auto& [field, type] : enum_types) {
      if (fmi3)
        o << "    <EnumerationType name=\"" << type.first << "\">\n";
      else
        o << "    <SimpleType name=\"" << type.first << "\">\n      <Enumeration>\n";
      for (std::size_t w = 0; w < type.second.size(); ++w)
        o << (fmi3 ? "      " : "        ") << "<Item name=\"" << xml(type.second[w]) << "\" value=\"" << w + 1 << "\"/>\n";
      o << (fmi3 ? "    </EnumerationType>\n" : "      </Enumeration>\n    </SimpleType>\n");
    }
    o << "  </TypeDefinitions>\n";
  }
  o << "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"invalid parameters, calls in the wrong state\"/>\n"
    << "  </LogCategories>\n"
    << "  <DefaultExperiment startTime=\"0\" stopTime=\"" << number(config::kStopTime) << "\" stepSize=\""
    << number(config::kStepSize) << "\"/>\n  <ModelVariables>\n";
  std::vector<std::size_t> outputs;  // value references
  for (std::size_t k = 0; k < vars.size(); ++k) {
    const auto& v = vars[k];
    const bool param = v.causality == Causality::parameter;
    if (v.causality == Causality::output) outputs.push_back(k);
    const bool start = v.causality == Causality::parameter || v.causality == Causality::input;
    std::string attributes = " name=\"" + xml(v.name) + "\" valueReference=\"" + std::to_string(k) + "\" causality=\"" +
                             causality(v.causality) + "\" variability=\"" + variability(v) + "\"" + (param ? " initial=\"exact\"" : "") +
                             "\n      description=\"" + xml(v.description) + "\"";
    std::string type;   // FMI 3.0 element / FMI 2.0 type element
    std::string typed;  // the type's attributes
    switch (v.type) {
      case Type::real:
        type = fmi3 ? "Float64" : "Real";
        typed = range(v) + (v.unit.empty() ? "" : " unit=\"" + xml(v.unit) + "\"") + (start ? " start=\"" + number(v.start) + "\"" : "");
        break;
      case Type::integer:
        type = fmi3 ? "Int32" : "Integer";
        typed = range(v) + (start ? " start=\"" + number(v.start) + "\"" : "");
        break;
      case Type::boolean:
        type = "Boolean";
        typed = start ? std::string(" start=\"") + (v.start != 0 ? "true" : "false") + "\"" : "";
        break;
      case Type::enumeration:
        type = "Enumeration";
        typed = " declaredType=\"" + enum_types[v.field].first + "\" start=\"" + number(v.start) + "\"";
        break;
    }
    if (fmi3)
      o << "    <" << type << attributes << typed << "/>\n";
    else
      o << "    <ScalarVariable" << attributes << ">\n      <" << type << typed << "/>\n    </ScalarVariable>\n";
  }
  // No output depends on an input at the same communication point (the inputs act in the next
  // step): dependencies="" tells an importer there is no algebraic loop through the FMU.
  o << "  </ModelVariables>\n  <ModelStructure>\n";
  if (fmi3) {
    for (std::size_t k : outputs) o << "    <Output valueReference=\"" << k << "\" dependencies=\"\"/>\n";
    for (std::size_t k : outputs) o << "    <InitialUnknown valueReference=\"" << k << "\" dependencies=\"\"/>\n";
  } else {  // FMI 2.0 names a variable by its 1-based index in ModelVariables
    o << "    <Outputs>\n";
    for (std::size_t k : outputs) o << "      <Unknown index=\"" << k + 1 << "\" dependencies=\"\"/>\n";
    o << "    </Outputs>\n    <InitialUnknowns>\n";
    for (std::size_t k : outputs) o << "      <Unknown index=\"" << k + 1 << "\" dependencies=\"\"/>\n";
    o << "    </InitialUnknowns>\n";
  }
  o << "  </ModelStructure>\n</fmiModelDescription>\n";
  std::ofstream out(argv[1], std::ios::binary);
  out << o.str();
  return out.good() ? 0 : 1;
}
