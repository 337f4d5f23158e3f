#include "tracepick/systems/framework/diagram_builder.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <stdexcept>

namespace tracepick::systems {
namespace {

// Class name without namespaces or template arguments, for default system names.
std::string ShortClassName(const System& system) {
  std::string name = NiceTypeName(typeid(system));
  const size_t template_start = name.find('<');
  if (template_start != std::string::npos) name = name.substr(0, template_start);
  const size_t scope = name.rfind("::");
  if (scope != std::string::npos) name = name.substr(scope + 2);
  return name;
}

}  // namespace

DiagramBuilder::DiagramBuilder(std::string diagram_name) : name_(std::move(diagram_name)) {
  if (name_.empty()) throw std::logic_error("DiagramBuilder: the diagram name must not be empty");
}

DiagramBuilder::~DiagramBuilder() = default;

void DiagramBuilder::ThrowIfBuilt(const char* api) const {
  if (built_) {
    throw std::logic_error(std::string("DiagramBuilder::") + api + ": the builder of diagram '" + name_ +
                           "' was already built; a DiagramBuilder is single-use");
  }
}

void DiagramBuilder::AddSystemImpl(std::unique_ptr<System> system, std::string name) {
  ThrowIfBuilt("AddSystem");
  if (system == nullptr) throw std::logic_error("DiagramBuilder::AddSystem: the system is null");
  if (index_of_.count(system.get()) != 0) {
    throw std::logic_error("DiagramBuilder::AddSystem: system '" + system->get_name() + "' was already added");
  }
  if (system->get_parent() != nullptr || system->is_frozen()) {
    throw std::logic_error("DiagramBuilder::AddSystem: system '" + system->GetPathName() +
                           "' already belongs to a diagram or has a context; add a new instance");
  }
  const auto taken = [&](const std::string& candidate) {
    return std::any_of(systems_.begin(), systems_.end(), [&](const auto& s) { return s->get_name() == candidate; });
  };
  if (name.empty()) name = system->get_name();
  if (name.empty()) {
    // Unnamed: the class name, made unique.
    const std::string base = ShortClassName(*system);
    name = base;
    for (int k = 2; taken(name); ++k) name = base + "_" + std::to_string(k);
  } else if (taken(name)) {
    throw std::logic_error("DiagramBuilder::AddSystem: diagram '" + name_ + "' already has a system named '" + name +
                           "'; system names must be unique within a diagram");
  }
  system->name_ = std::move(name);
  system->Freeze();
  index_of_[system.get()] = static_cast<int>(systems_.size());
  systems_.push_back(std::move(system));
}

int DiagramBuilder::IndexOf(const char* api, const System& system, const char* role) const {
  auto found = index_of_.find(&system);
  if (found != index_of_.end()) return found->second;
  // Inside a subdiagram of this builder? Say so: the fix is to export the port.
  for (const System* s = system.get_parent(); s != nullptr; s = s->get_parent()) {
    if (index_of_.count(s) != 0) {
      throw std::logic_error(std::string("DiagramBuilder::") + api + ": the " + role + " system '" +
                             system.GetPathName() + "' is inside subdiagram '" + s->get_name() +
                             "'; export the port from that diagram (ExportInput/ExportOutput) and connect the "
                             "subdiagram's port instead");
    }
  }
  throw std::logic_error(std::string("DiagramBuilder::") + api + ": the " + role + " system '" + system.get_name() +
                         "' was not added to the builder of diagram '" + name_ + "'");
}

Diagram::PortLocator DiagramBuilder::Locate(const char* api, const InputPort& input) const {
  return {IndexOf(api, input.get_system(), "input's"), input.get_index()};
}

Diagram::PortLocator DiagramBuilder::Locate(const char* api, const OutputPort& output) const {
  return {IndexOf(api, output.get_system(), "output's"), output.get_index()};
}

std::string DiagramBuilder::Describe(const PortBase& port, bool input) const {
  return std::string(input ? "input" : "output") + " port '" + port.get_name() + "' (" + port.DescribeType() +
         ") of system '" + port.get_system().get_name() + "'";
}

void DiagramBuilder::CheckCompatible(const char* api, const PortBase& from, bool from_is_input, const InputPort& to,
                                     const std::string& verb) const {
  std::string problem;
  if (from.get_data_type() != to.get_data_type()) {
    problem = "a vector port and an abstract port cannot be connected";
  } else if (from.is_vector() && from.size() != to.size()) {
    problem = "the vector sizes differ (" + std::to_string(from.size()) + " vs " + std::to_string(to.size()) + ")";
  } else if (!from.is_vector() && !from.model_value().is_same_type(to.model_value())) {
    problem = "the value types differ (" + from.model_value().type_name() + " vs " + to.model_value().type_name() +
              ")";
  }
  if (!problem.empty()) {
    throw std::logic_error(std::string("DiagramBuilder::") + api + ": cannot " + verb + " " +
                           Describe(from, from_is_input) + " to " + Describe(to, true) + " in diagram '" + name_ +
                           "': " + problem);
  }
}

void DiagramBuilder::CheckInputFree(const char* api, const InputPort& input, const PortLocator& where) const {
  for (const auto& connection : connections_) {
    if (connection.destination.system == where.system && connection.destination.port == where.port) {
      const OutputPort& source = systems_[connection.source.system]->get_output_port(connection.source.port);
      throw std::logic_error(std::string("DiagramBuilder::") + api + ": " + Describe(input, true) +
                             " is already connected to " + Describe(source, false) +
                             "; an input has exactly one source");
    }
  }
  for (const auto& exported : inputs_) {
    for (const auto& target : exported.targets) {
      if (target.system == where.system && target.port == where.port) {
        throw std::logic_error(std::string("DiagramBuilder::") + api + ": " + Describe(input, true) +
                               " is already fed by diagram input '" + exported.name +
                               "'; an input has exactly one source");
      }
    }
  }
}

void DiagramBuilder::Connect(const OutputPort& output, const InputPort& input) {
  ThrowIfBuilt("Connect");
  const PortLocator source = Locate("Connect", output);
  const PortLocator destination = Locate("Connect", input);
  CheckInputFree("Connect", input, destination);
  CheckCompatible("Connect", output, false, input, "connect");
  connections_.push_back({source, destination});
}

void DiagramBuilder::Connect(const System& source, const System& destination) {
  ThrowIfBuilt("Connect");
  Connect(source.get_output_port(), destination.get_input_port());
}

int DiagramBuilder::ExportInput(const InputPort& input, std::string name) {
  ThrowIfBuilt("ExportInput");
  const PortLocator target = Locate("ExportInput", input);
  CheckInputFree("ExportInput", input, target);
  if (name.empty()) name = input.get_name();
  for (int i = 0; i < static_cast<int>(inputs_.size()); ++i) {
    if (inputs_[i].name == name) {
      const PortLocator first = inputs_[i].targets.front();
      CheckCompatible("ExportInput", systems_[first.system]->get_input_port(first.port), true, input,
                      "fan out diagram input '" + name + "' from");
      inputs_[i].targets.push_back(target);
      return i;
    }
  }
  inputs_.push_back({std::move(name), {target}});
  return static_cast<int>(inputs_.size()) - 1;
}

void DiagramBuilder::ConnectInput(std::string_view name, const InputPort& input) {
  ThrowIfBuilt("ConnectInput");
  for (const auto& exported : inputs_) {
    if (exported.name == name) {
      ExportInput(input, std::string(name));
      return;
    }
  }
  std::string names;
  for (const auto& exported : inputs_) names += (names.empty() ? "'" : ", '") + exported.name + "'";
  throw std::logic_error("DiagramBuilder::ConnectInput: diagram '" + name_ + "' has no input named '" +
                         std::string(name) + "' (its inputs: " + (names.empty() ? "none" : names) +
                         "); create it with ExportInput first");
}

int DiagramBuilder::ExportOutput(const OutputPort& output, std::string name) {
  ThrowIfBuilt("ExportOutput");
  const PortLocator source = Locate("ExportOutput", output);
  if (name.empty()) name = output.get_name();
  for (const auto& exported : outputs_) {
    if (exported.name == name) {
      throw std::logic_error("DiagramBuilder::ExportOutput: diagram '" + name_ + "' already has an output named '" +
                             name + "'; output names must be unique (pass another name)");
    }
  }
  outputs_.push_back({std::move(name), source});
  return static_cast<int>(outputs_.size()) - 1;
}

bool DiagramBuilder::IsConnectedOrExported(const InputPort& input) const {
  auto found = index_of_.find(&input.get_system());
  if (found == index_of_.end()) return false;
  const PortLocator where{found->second, input.get_index()};
  for (const auto& connection : connections_) {
    if (connection.destination.system == where.system && connection.destination.port == where.port) return true;
  }
  for (const auto& exported : inputs_) {
    for (const auto& target : exported.targets) {
      if (target.system == where.system && target.port == where.port) return true;
    }
  }
  return false;
}

std::vector<const System*> DiagramBuilder::GetSystems() const {
  std::vector<const System*> systems;
  for (const auto& system : systems_) systems.push_back(system.get());
  return systems;
}

void DiagramBuilder::ThrowIfMissingInputs() const {
  std::vector<std::string> missing;
  for (const auto& system : systems_) {
    for (int i = 0; i < system->num_input_ports(); ++i) {
      const InputPort& input = system->get_input_port(i);
      if (input.is_required() && !IsConnectedOrExported(input)) missing.push_back(Describe(input, true));
    }
  }
  if (missing.empty()) return;
  std::string message = "DiagramBuilder::Build: diagram '" + name_ + "' has " + std::to_string(missing.size()) +
                        " required input port(s) that are neither connected nor exported:";
  for (const auto& line : missing) message += "\n  - " + line;
  message += "\nConnect or ExportInput each of them, or declare the port optional (InputPortOptions{false}).";
  throw std::logic_error(message);
}

// The port graph: node per subsystem port. Edges: output -> connected inputs, and input ->
// outputs of the same subsystem that feed through directly. A cycle is an algebraic loop.
void DiagramBuilder::ThrowIfAlgebraicLoop(std::vector<std::pair<int, int>>* diagram_feedthroughs) const {
  struct Node {
    int system;
    int port;
    bool input;
    bool operator<(const Node& o) const {
      return std::tie(system, port, input) < std::tie(o.system, o.port, o.input);
    }
  };
  std::map<Node, std::vector<Node>> edges;
  for (const auto& c : connections_) {
    edges[{c.source.system, c.source.port, false}].push_back({c.destination.system, c.destination.port, true});
  }
  for (int s = 0; s < static_cast<int>(systems_.size()); ++s) {
    for (const auto& [in, out] : systems_[s]->GetDirectFeedthroughs()) {
      edges[{s, in, true}].push_back({s, out, false});
    }
  }
  const auto describe = [&](const Node& n) {
    return n.input ? Describe(systems_[n.system]->get_input_port(n.port), true)
                   : Describe(systems_[n.system]->get_output_port(n.port), false);
  };

  enum class Mark { kNew, kOnStack, kDone };
  std::map<Node, Mark> mark;
  std::vector<Node> stack;
  std::function<void(const Node&)> visit = [&](const Node& node) {
    mark[node] = Mark::kOnStack;
    stack.push_back(node);
    for (const Node& next : edges[node]) {
      const Mark m = mark.count(next) ? mark[next] : Mark::kNew;
      if (m == Mark::kOnStack) {
        auto first = std::find_if(stack.begin(), stack.end(), [&](const Node& n) {
          return !(n < next) && !(next < n);
        });
        // Print the cycle starting at an input port: "input -> output it feeds through -> ..."
        std::vector<Node> cycle(first, stack.end());
        // (the input of the earliest-added system, so the text does not depend on search order).
        auto start = cycle.end();
        for (auto it = cycle.begin(); it != cycle.end(); ++it) {
          if (it->input && (start == cycle.end() || *it < *start)) start = it;
        }
        std::rotate(cycle.begin(), start, cycle.end());
        std::string message = "DiagramBuilder::Build: algebraic loop in diagram '" + name_ +
                              "' (each output below depends directly on the input before it):";
        for (const Node& n : cycle) message += "\n  " + describe(n) + " ->";
        message += "\n  " + describe(cycle.front());
        message += "\nBreak the loop with a system whose output depends only on its state (e.g. a ZeroOrderHold), "
                   "or declare narrower prerequisites on the output if it does not really read that input.";
        throw std::logic_error(message);
      }
      if (m == Mark::kNew) visit(next);
    }
    stack.pop_back();
    mark[node] = Mark::kDone;
  };
  for (const auto& [node, unused] : edges) {
    if (!mark.count(node)) visit(node);
  }

  // The diagram's own feedthrough: exported input i reaches exported output o.
  for (int i = 0; i < static_cast<int>(inputs_.size()); ++i) {
    std::set<Node> seen;
    std::vector<Node> frontier;
    for (const auto& t : inputs_[i].targets) frontier.push_back({t.system, t.port, true});
    while (!frontier.empty()) {
      Node n = frontier.back();
      frontier.pop_back();
      if (!seen.insert(n).second) continue;
      auto found = edges.find(n);
      if (found != edges.end()) {
        for (const Node& next : found->second) frontier.push_back(next);
      }
    }
    for (int o = 0; o < static_cast<int>(outputs_.size()); ++o) {
      if (seen.count({outputs_[o].source.system, outputs_[o].source.port, false})) {
        diagram_feedthroughs->emplace_back(i, o);
      }
    }
  }
}

std::unique_ptr<Diagram> DiagramBuilder::Build() {
  ThrowIfBuilt("Build");
  if (systems_.empty()) {
    throw std::logic_error("DiagramBuilder::Build: diagram '" + name_ + "' has no systems");
  }
  ThrowIfMissingInputs();
  std::vector<std::pair<int, int>> feedthroughs;
  ThrowIfAlgebraicLoop(&feedthroughs);
  std::vector<Diagram::ExportedInput> inputs;
  for (auto& input : inputs_) inputs.push_back({input.name, input.targets});
  std::vector<Diagram::ExportedOutput> outputs;
  for (auto& output : outputs_) outputs.push_back({output.name, output.source});
  built_ = true;
  index_of_.clear();
  return std::unique_ptr<Diagram>(new Diagram(name_, std::move(systems_), std::move(connections_), std::move(inputs),
                                              std::move(outputs), std::move(feedthroughs)));
}

}  // namespace tracepick::systems
