#pragma once
// Facts about the bad-input corpus tests/data/scenes/bad/ that its two tests share
// (tests/scene/bad_corpus_test.cpp in-process, tests/cli/reliability_test.cpp end to end).
#include <set>
#include <string>

namespace articula::test {

// Scenes whose text is valid: their error is in the mesh file, which the io module reads when a
// render starts, so their message is checked only through the executable (reliability_test); the
// scene test checks that their text loads.
inline const std::set<std::string> kFoundWhenMeshesLoad = {
    "mesh_empty_file",    "mesh_garbage_glb",    "mesh_nan_vertex", "mesh_no_triangles",
    "mesh_truncated_stl", "mesh_zero_triangles", "mesh_collada_array_without_count"};

}  // namespace articula::test
