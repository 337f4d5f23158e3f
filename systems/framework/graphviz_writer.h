#pragma once

#include <string>

namespace tracepick::systems {

class System;

/// Helpers for System::GetGraphvizString(). A leaf is a record node with one field per port
/// (inputs left, outputs right) and edges attach to those named fields; a diagram is a cluster
/// whose exported inputs (blue) and outputs (green) are small nodes on its border.
namespace graphviz {

/// Escapes text for a record label field.
std::string EscapeRecord(const std::string& text);
/// Escapes text for a double-quoted DOT string.
std::string EscapeQuoted(const std::string& text);
/// Where an edge to/from port `port` of `system` attaches.
std::string InputEndpoint(const System& system, int port);
std::string OutputEndpoint(const System& system, int port);

}  // namespace graphviz
}  // namespace tracepick::systems
