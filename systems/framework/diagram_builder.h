#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tracepick/systems/framework/diagram.h"

namespace tracepick::systems {

/// Assembles a Diagram: add systems, connect ports, export inputs and outputs, Build().
///
/// Checks happen as early as possible and every error (std::logic_error) names the systems, the
/// ports and the types or sizes involved:
///  - Connect: both systems belong to this builder, vector vs abstract, sizes, value types, an
///    input connected or exported at most once;
///  - Build: every required input is connected or exported (all missing ones are listed), and
///    there is no algebraic loop (the whole cycle is printed).
/// A builder is single-use: after Build() every call throws.
class DiagramBuilder {
 public:
  explicit DiagramBuilder(std::string diagram_name = "diagram");
  ~DiagramBuilder();
  DiagramBuilder(const DiagramBuilder&) = delete;
  DiagramBuilder& operator=(const DiagramBuilder&) = delete;

  /// Takes ownership; returns the system for wiring. An unnamed system gets its class name
  /// (made unique with a suffix); explicitly named systems must have unique names. If adding
  /// fails (std::logic_error), the system is destroyed.
  template <class S>
  S* AddSystem(std::unique_ptr<S> system) {
    static_assert(std::is_base_of_v<System, S>, "AddSystem takes a System");
    S* raw = system.get();
    AddSystemImpl(std::unique_ptr<System>(system.release()), "");
    return raw;
  }
  /// Constructs an S in place.
  template <class S, typename... Args>
  S* AddSystem(Args&&... args) {
    return AddSystem(std::make_unique<S>(std::forward<Args>(args)...));
  }
  template <class S>
  S* AddNamedSystem(std::string name, std::unique_ptr<S> system) {
    static_assert(std::is_base_of_v<System, S>, "AddNamedSystem takes a System");
    S* raw = system.get();
    AddSystemImpl(std::unique_ptr<System>(system.release()), std::move(name));
    return raw;
  }
  template <class S, typename... Args>
  S* AddNamedSystem(std::string name, Args&&... args) {
    return AddNamedSystem(std::move(name), std::make_unique<S>(std::forward<Args>(args)...));
  }

  /// Connects an output of one added system to an input of another (or the same) one.
  void Connect(const OutputPort& output, const InputPort& input);
  /// Connects the only output of `source` to the only input of `destination`.
  void Connect(const System& source, const System& destination);

  /// Makes `input` an input of the diagram called `name` (default: the port's name). If the
  /// diagram already has an input of that name, `input` is fed from it too (fan-out); its type
  /// and size must match. Returns the diagram input index.
  int ExportInput(const InputPort& input, std::string name = "");
  /// Feeds `input` from the existing diagram input `name` (fan-out).
  void ConnectInput(std::string_view name, const InputPort& input);
  /// Makes `output` an output of the diagram (default name: the port's name; names are unique).
  int ExportOutput(const OutputPort& output, std::string name = "");

  bool IsConnectedOrExported(const InputPort& input) const;
  /// The systems added so far, in order.
  std::vector<const System*> GetSystems() const;
  bool already_built() const { return built_; }

  /// Checks the diagram and returns it. The builder cannot be used afterwards.
  std::unique_ptr<Diagram> Build();

 private:
  using PortLocator = Diagram::PortLocator;

  void AddSystemImpl(std::unique_ptr<System> system, std::string name);
  void ThrowIfBuilt(const char* api) const;
  int IndexOf(const char* api, const System& system, const char* role) const;
  PortLocator Locate(const char* api, const InputPort& input) const;
  PortLocator Locate(const char* api, const OutputPort& output) const;
  std::string Describe(const PortBase& port, bool input) const;
  void CheckCompatible(const char* api, const PortBase& from, bool from_is_input, const InputPort& to,
                       const std::string& verb) const;
  void CheckInputFree(const char* api, const InputPort& input, const PortLocator& where) const;
  void ThrowIfMissingInputs() const;
  void ThrowIfAlgebraicLoop(std::vector<std::pair<int, int>>* diagram_feedthroughs) const;

  struct ExportedInput {
    std::string name;
    std::vector<PortLocator> targets;
  };
  struct ExportedOutput {
    std::string name;
    PortLocator source;
  };

  std::string name_;
  bool built_{false};
  std::vector<std::unique_ptr<System>> systems_;
  std::unordered_map<const System*, int> index_of_;
  std::vector<Diagram::Connection> connections_;
  std::vector<ExportedInput> inputs_;
  std::vector<ExportedOutput> outputs_;
};

}  // namespace tracepick::systems
