#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tracepick/systems/framework/diagram_context.h"
#include "tracepick/systems/framework/system.h"

namespace tracepick::systems {

class LeafSystem;

/// A System made of subsystems wired together; built by DiagramBuilder and immutable after.
/// Its context holds one subcontext per subsystem. Diagrams nest.
class Diagram final : public System {
 public:
  /// (subsystem index, port index) inside this diagram.
  struct PortLocator {
    int system;
    int port;
  };
  struct Connection {
    PortLocator source;       ///< an output port
    PortLocator destination;  ///< an input port
  };

  ~Diagram() override;

  int num_subsystems() const { return static_cast<int>(systems_.size()); }
  const System& get_subsystem(int index) const;
  /// Direct subsystem by name; throws listing the names if there is none.
  const System& GetSubsystemByName(std::string_view name) const;
  bool HasSubsystemNamed(std::string_view name) const;

  const std::vector<Connection>& connections() const { return connections_; }
  /// For each diagram input: the subsystem inputs it feeds (fan-out).
  const std::vector<std::vector<PortLocator>>& exported_inputs() const { return exported_inputs_; }
  /// For each diagram output: the subsystem output it exposes.
  const std::vector<PortLocator>& exported_outputs() const { return exported_outputs_; }

  /// The context of `subsystem` (a direct or nested subsystem) inside `context`, a context of
  /// this diagram. Throws std::logic_error if `subsystem` is not inside this diagram.
  const Context& GetSubsystemContext(const System& subsystem, const Context& context) const;
  Context& GetMutableSubsystemContext(const System& subsystem, Context* context) const;

  void GetLeafSystemsAndContexts(Context* context,
                                 std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const override;

  std::vector<std::pair<int, int>> GetDirectFeedthroughs() const override { return feedthroughs_; }
  std::unique_ptr<Context> AllocateContext() const override;
  void WireContext(Context* context) const override;
  void WriteGraphviz(std::ostream& out) const override;

 private:
  friend class DiagramBuilder;

  struct ExportedInput {
    std::string name;
    std::vector<PortLocator> targets;
  };
  struct ExportedOutput {
    std::string name;
    PortLocator source;
  };

  Diagram(std::string name, std::vector<std::unique_ptr<System>> systems, std::vector<Connection> connections,
          std::vector<ExportedInput> inputs, std::vector<ExportedOutput> outputs,
          std::vector<std::pair<int, int>> feedthroughs);

  void DoSetDefaultContext(Context* context) const override;
  void DoSetRandomContext(Context* context, RandomGenerator* generator) const override;
  void DoCopyContext(const Context& source, Context* target) const override;

  std::vector<int> PathTo(const System& subsystem) const;

  std::vector<std::unique_ptr<System>> systems_;
  std::vector<Connection> connections_;
  std::vector<std::vector<PortLocator>> exported_inputs_;
  std::vector<PortLocator> exported_outputs_;
  std::vector<std::pair<int, int>> feedthroughs_;
};

}  // namespace tracepick::systems
