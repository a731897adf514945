// SPDX-License-Identifier: BSD-3-Clause
// Writes the FMU's modelDescription.xml (FMI 2.0, co-simulation) from the variable list of
// model.hpp, i.e. from the controller's field table: no parameter is written down twice.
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
  return c == Causality::parameter ? "parameter" : c == Causality::input ? "input" : "output";
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s modelDescription.xml\n", argv[0]);
    return 2;
  }
  // The Enumeration types: field -> (name, items).
  std::map<int, std::pair<std::string, std::vector<std::string>>> enum_types;
#ifdef NANFSMC_FMU_PLANT
  const auto vars = plant_variables<config::Plant>(config::preset());
  const bool serialize = false;
#else
  using C = config::Controller;
  const auto vars = variables<C>(config::preset(), config::kOutputUnit, config::kCommandUnit);
  const auto& fields = table<Traits<C>::Channel>().fields();
  for (const auto& v : vars)
    if (v.type == Type::enumeration) enum_types[v.field] = {fields[std::size_t(v.field)].name, fields[std::size_t(v.field)].words};
  const bool serialize = true;
#endif
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"" << config::kModelIdentifier << "\" guid=\"" << config::kGuid
    << "\"\n  description=\"" << xml(config::kDescription) << "\" generationTool=\"nanfsmc " << config::kVersion
    << "\" version=\"" << config::kVersion << "\"\n  variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n"
    << "  <CoSimulation modelIdentifier=\"" << config::kModelIdentifier
    << "\" canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\""
    << (serialize ? "true" : "false") << "\"/>\n";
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
      o << "    <SimpleType name=\"" << type.first << "\">\n      <Enumeration>\n";
      for (std::size_t w = 0; w < type.second.size(); ++w)
        o << "        <Item name=\"" << xml(type.second[w]) << "\" value=\"" << w + 1 << "\"/>\n";
      o << "      </Enumeration>\n    </SimpleType>\n";
    }
    o << "  </TypeDefinitions>\n";
  }
  o << "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"invalid parameters, calls in the wrong state\"/>\n"
    << "  </LogCategories>\n"
    << "  <DefaultExperiment startTime=\"0\" stopTime=\"" << number(config::kStopTime) << "\" stepSize=\""
    << number(config::kStepSize) << "\"/>\n  <ModelVariables>\n";
  std::vector<int> outputs;
  for (std::size_t k = 0; k < vars.size(); ++k) {
    const auto& v = vars[k];
    const bool param = v.causality == Causality::parameter;
    const char* variability = param ? "fixed" : (v.causality == Causality::input && v.type == Type::real) ? "continuous" : "discrete";
    if (v.causality == Causality::output) outputs.push_back(int(k) + 1);
    o << "    <ScalarVariable name=\"" << xml(v.name) << "\" valueReference=\"" << k << "\" causality=\"" << causality(v.causality)
      << "\" variability=\"" << variability << "\"";
    if (param) o << " initial=\"exact\"";
    o << "\n      description=\"" << xml(v.description) << "\">\n      ";
    const bool start = v.causality != Causality::output;
    std::string range;  // the declared range, where the model declares one
    if (std::isfinite(v.min)) range += " min=\"" + number(v.min) + "\"";
    if (std::isfinite(v.max)) range += " max=\"" + number(v.max) + "\"";
    switch (v.type) {
      case Type::real:
        o << "<Real" << range;
        if (!v.unit.empty()) o << " unit=\"" << xml(v.unit) << "\"";
        if (start) o << " start=\"" << number(v.start) << "\"";
        break;
      case Type::integer:
        o << "<Integer" << range;
        if (start) o << " start=\"" << number(v.start) << "\"";
        break;
      case Type::boolean:
        o << "<Boolean";
        if (start) o << " start=\"" << (v.start != 0 ? "true" : "false") << "\"";
        break;
      case Type::enumeration:
        o << "<Enumeration declaredType=\"" << enum_types[v.field].first << "\" start=\"" << number(v.start) << "\"";
        break;
    }
    o << "/>\n    </ScalarVariable>\n";
  }
  // No output depends on an input at the same communication point (the inputs act in the next
  // fmi2DoStep): dependencies="" tells an importer there is no algebraic loop through the FMU.
  o << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
  for (int i : outputs) o << "      <Unknown index=\"" << i << "\" dependencies=\"\"/>\n";
  o << "    </Outputs>\n    <InitialUnknowns>\n";
  for (int i : outputs) o << "      <Unknown index=\"" << i << "\" dependencies=\"\"/>\n";
  o << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  std::ofstream out(argv[1], std::ios::binary);
  out << o.str();
  return out.good() ? 0 : 1;
}
