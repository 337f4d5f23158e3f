// (Re)writes the thesis part meshes of models/parts in millimetres:
//   generate_part_meshes [output_dir]   (default: the models/parts folder of this source tree)
// tests/parts checks that the committed files equal what this program writes.
#include <cstdio>
#include <exception>
#include <string>

#include "tracepick/common/mesh_io.h"
#include "tracepick/plants/parts/part_meshes.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("usage: %s [DIR]\nRewrites the five thesis part meshes (mm) into DIR (default: models/parts).\n", argv[0]);
    return 0;
  }
  try {
    const std::string dir = argc > 1 ? argv[1] : tracepick::motion::ModelsDirectory() + "/parts";
    for (const auto& part : tracepick::parts::ThesisPartMeshes()) {
      const std::string path = dir + "/" + part.file;
      // CAD files are usually in mm: write mm, so the catalogue shows how to scale user parts.
      tracepick::WriteMesh(part.mesh_M.Transformed(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Constant(1000.0)),
                           path);
      std::printf("%s: %zu triangles, volume %.1f cm^3\n", path.c_str(), part.mesh_M.triangles.size(),
                  part.mesh_M.Volume() * 1e6);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generate_part_meshes: %s\n", e.what());
    return 1;
  }
  return 0;
}
