#pragma once
// Part of loadMesh (mesh_loader.hpp), apart so that it can be read on its own.
//
// assimp 5.2.5 (Debian 12) never returns, or overflows its stack, on some damaged or hostile files.
// Found by fuzzing the test meshes and assets with truncations and byte mutations (the test
// tests/io/mesh_fuzz_test.cpp keeps a deterministic sample of that fuzzing) and by hand:
//   - PLY whose header lacks its "end_header" line or holds a line that is no header keyword
//     (hangs), and ASCII PLY with a huge list length, "9999999999 13 14 30" as a face (hangs);
//   - Collada whose index list <p> or <h> holds anything but digits and white space, "0 1.5 2"
//     (hangs), nodes that <instance_node> themselves or an ancestor (stack overflow), and an
//     <accessor> that reads more values than its data array's count (a <float_array> without a
//     count is empty: a null pointer read; found by fuzz/fuzz_mesh_loader);
//   - binary glTF whose header or chunk length exceeds the file (reads and allocates what it
//     claims: minutes for 4 GB);
//   - FBX, ascii or binary, whose object-object connections form a cycle (stack overflow);
//   - anything nested or chained past the limits below (stack overflow: glTF JSON 200 000 levels
//     deep, a chain of 100 000 glTF nodes, 100 000 nested Collada <node>s), and node graphs that
//     share nodes between parents so that the tree assimp builds grows exponentially.
// These are refused here, before assimp sees them. A PLY file is checked in full (header, then
// the body walked element by element, ASCII or binary); the other formats only in the parts named.
// The checks go by content, not by extension, because assimp guesses a format from the content
// when the extension's reader declines. Other bugs surely remain: a process sandbox around the
// import would be the complete answer.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace articula::io {

// Limits on what assimp reads recursively, far beyond any real mesh (the UR and Panda
// descriptions' Collada files nest 8 XML levels and one node level, with at most 8 nodes):
// JSON (glTF), XML (Collada, and what assimp would guess from the content), ascii FBX scopes and
// binary FBX records nest at most kMaxMeshNesting levels; node trees (glTF children, Collada
// <node> and <instance_node>, FBX connections) are at most kMaxMeshNodeDepth deep and hold at
// most kMaxMeshNodes nodes once each is placed under each of its parents.
inline constexpr std::size_t kMaxMeshNesting = 256;
inline constexpr std::uint64_t kMaxMeshNodeDepth = 256;
inline constexpr std::uint64_t kMaxMeshNodes = 1'000'000;

// Throws InputError("<file>: <reason> (checked before assimp, ...)") if bytes, the content of
// file (named in messages only), are one of the inputs above. Anything else passes.
void refuseInputsThatBreakAssimp(const std::filesystem::path& file, std::string_view bytes);

}  // namespace articula::io
