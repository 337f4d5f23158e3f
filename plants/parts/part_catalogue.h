#pragma once

#include <map>
#include <string>
#include <vector>

#include "tracepick/plants/parts/part_type.h"

namespace tracepick::parts {

/// The part types a scene may contain, by name. Loaded from a YAML catalogue (format in
/// models/parts/README.md): each entry names a mesh file (STL or OBJ, relative to the YAML file)
/// or a primitive, a scale, a density or a mass, friction, restitution, color and optionally a
/// collision override. Loading moves every mesh into its part frame P (origin at the centre of
/// mass, axes along the principal axes of inertia), so users can add their own CAD parts in any
/// CAD frame.
class PartCatalogue {
 public:
  PartCatalogue() = default;

  /// Throws std::runtime_error whose message names the file, the entry and the field: unreadable
  /// or malformed YAML, unknown keys, missing mesh file, zero/negative/non-finite mass, density or
  /// scale, both or neither of mass and density, an open or inward-wound mesh (volume <= 0).
  static PartCatalogue LoadFile(const std::string& yaml_path);
  /// LoadFile(DefaultPartCatalogueFile()): the five thesis parts.
  static PartCatalogue LoadDefault();

  /// Throws std::out_of_range naming the unknown name and the known ones.
  const PartType& Get(const std::string& name) const;
  bool Contains(const std::string& name) const { return parts_.count(name) > 0; }
  /// Names in alphabetical order.
  std::vector<std::string> names() const;
  int size() const { return static_cast<int>(parts_.size()); }
  /// Validates the part (PartType::Validate); throws std::invalid_argument on a duplicate name.
  void Add(PartType part);

 private:
  std::map<std::string, PartType> parts_;
};

/// Absolute path of models/parts/catalogue.yaml (found through motion::ModelsDirectory(), so
/// TRACEPICK_MODELS_DIR applies). Throws std::runtime_error when it does not exist.
std::string DefaultPartCatalogueFile();

}  // namespace tracepick::parts
