#pragma once
// Part of loadMesh (mesh_loader.hpp): the one door through which every file read on behalf of a
// mesh passes: the mesh file itself, and each file it refers to (glTF buffers, an OBJ's material
// library, Collada and FBX externals, texture images), whether assimp or io asks for it.
//
// A file is opened once (O_NONBLOCK, so that a FIFO cannot hang the open), and the descriptor
// opened is what is checked and read: it must be a regular file (not a FIFO, a device such as
// /dev/zero, a socket or a directory), the file it really is (its path resolved by the kernel,
// /proc/self/fd) must lie under one of the allowed folders, and it may have at most
// kMaxMeshFileBytes. Swapping a folder for a symbolic link after the scene checked a path cannot
// let an outside file in: the check is on the file opened, and its bytes come from that descriptor.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/input_file.hpp"

namespace Assimp {
class IOSystem;
}

namespace articula::io {

// The most bytes read from any one file for a mesh (the mesh file or a file it refers to): the
// limit on every file articula reads whole (common/input_file.hpp), 500 times the largest mesh
// of the UR and Panda descriptions (2 MB). The whole file is held in memory while assimp imports it.
inline constexpr std::uint64_t kMaxMeshFileBytes = kMaxInputFileBytes;

// What MeshFiles::read found.
struct MeshFileRead {
  const std::string* bytes = nullptr;  // the whole file, when it was read
  std::string error;                   // errno's text, when it could not be opened or read
  // When it is refused, why, as a clause naming the file: "/abs/x is a FIFO, not a regular file"
  // (or a directory, a character or block device, a socket), "/abs/real is outside the folders the
  // scene may read; --allow-path /abs would allow it", "/abs/x has N bytes, more than the limit of
  // 1 GiB for one file of a mesh".
  std::optional<std::string> refused;
  std::string notRegular;  // what it is instead, when that is why: "a FIFO", "a directory"
};

class MeshFiles {
 public:
  // folders: the folders a file may lie under (absolute; made canonical here). Empty: the folder
  // of the first file read (the mesh file), where it really is.
  explicit MeshFiles(const std::vector<std::filesystem::path>& folders);

  // Called after each open(2), before the checks (tests swap folders there).
  std::function<void(const std::string&)> afterOpenForTesting;

  // The file at path (relative to the working directory, as open(2) takes it), opened, checked
  // and read once: the same path asked again gives the same bytes (or the same answer).
  MeshFileRead read(const std::string& path);

  // Whether path names anything, for assimp's Exists(): stat(2), which neither opens nor blocks.
  bool exists(const std::string& path) const;

  // The first file refused (as it was asked for) and why: the mesh load fails with it, whatever
  // assimp made of the missing file.
  const std::optional<std::pair<std::string, std::string>>& firstRefusal() const { return firstRefusal_; }

  // An assimp IOSystem whose every Open goes through read(); for Importer::SetIOHandler, which
  // takes ownership. This MeshFiles must outlive it.
  Assimp::IOSystem* newIoSystem();

 private:
  std::vector<std::filesystem::path> folders_;  // canonical
  std::map<std::string, MeshFileRead> read_;
  std::map<std::string, std::string> bytes_;
  std::optional<std::pair<std::string, std::string>> firstRefusal_;
};

}  // namespace articula::io
