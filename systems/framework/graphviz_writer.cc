#include "tracepick/systems/framework/graphviz_writer.h"

#include <ostream>

#include "tracepick/systems/framework/diagram.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {
namespace graphviz {

std::string EscapeRecord(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (std::string("{}|<>\"\\ ").find(c) != std::string::npos) escaped += '\\';
    escaped += c;
  }
  return escaped;
}

std::string EscapeQuoted(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '"' || c == '\\') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

std::string InputEndpoint(const System& system, int port) {
  if (dynamic_cast<const Diagram*>(&system) != nullptr) return system.graphviz_id() + "_in" + std::to_string(port);
  return system.graphviz_id() + ":u" + std::to_string(port) + ":w";
}

std::string OutputEndpoint(const System& system, int port) {
  if (dynamic_cast<const Diagram*>(&system) != nullptr) return system.graphviz_id() + "_out" + std::to_string(port);
  return system.graphviz_id() + ":y" + std::to_string(port) + ":e";
}

}  // namespace graphviz

void LeafSystem::WriteGraphviz(std::ostream& out) const {
  using graphviz::EscapeRecord;
  std::string label = "{";
  if (num_input_ports() > 0) {
    label += "{";
    for (int i = 0; i < num_input_ports(); ++i) {
      label += (i ? "|" : "") + std::string("<u") + std::to_string(i) + "> " + EscapeRecord(get_input_port(i).get_name());
    }
    label += "}|";
  }
  label += EscapeRecord(get_name()) + "\\n" + EscapeRecord(NiceTypeName(typeid(*this)));
  if (num_output_ports() > 0) {
    label += "|{";
    for (int i = 0; i < num_output_ports(); ++i) {
      label += (i ? "|" : "") + std::string("<y") + std::to_string(i) + "> " +
               EscapeRecord(get_output_port(i).get_name());
    }
    label += "}";
  }
  label += "}";
  out << "  " << graphviz_id() << " [shape=record, label=\"" << label << "\"];\n";
}

void Diagram::WriteGraphviz(std::ostream& out) const {
  using graphviz::EscapeQuoted;
  out << "  subgraph cluster_" << graphviz_id() << " {\n"
      << "  label=\"" << EscapeQuoted(get_name()) << "\";\n"
      << "  style=rounded;\n";
  for (int i = 0; i < num_input_ports(); ++i) {
    out << "  " << graphviz_id() << "_in" << i << " [shape=box, style=rounded, color=blue, label=\""
        << EscapeQuoted(get_input_port(i).get_name()) << "\"];\n";
  }
  for (int i = 0; i < num_output_ports(); ++i) {
    out << "  " << graphviz_id() << "_out" << i << " [shape=box, style=rounded, color=green4, label=\""
        << EscapeQuoted(get_output_port(i).get_name()) << "\"];\n";
  }
  for (const auto& system : systems_) system->WriteGraphviz(out);
  for (const Connection& c : connections_) {
    out << "  " << graphviz::OutputEndpoint(*systems_[c.source.system], c.source.port) << " -> "
        << graphviz::InputEndpoint(*systems_[c.destination.system], c.destination.port) << ";\n";
  }
  for (int i = 0; i < num_input_ports(); ++i) {
    for (const PortLocator& target : exported_inputs_[i]) {
      out << "  " << graphviz_id() << "_in" << i << " -> "
          << graphviz::InputEndpoint(*systems_[target.system], target.port) << " [color=blue];\n";
    }
  }
  for (int i = 0; i < num_output_ports(); ++i) {
    const PortLocator& source = exported_outputs_[i];
    out << "  " << graphviz::OutputEndpoint(*systems_[source.system], source.port) << " -> " << graphviz_id()
        << "_out" << i << " [color=green4];\n";
  }
  out << "  }\n";
}

}  // namespace tracepick::systems
