// What a grader can ask about the scene graph itself, beside the pixels: how many nodes of each
// type it has (lab 1: "a pyramid is one IndexedFaceSet with 5 faces"), which DEF names exist and
// how often they are USEd, and the shape of every IndexedFaceSet.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

class SoNode;

namespace glgrade::vrml {

// Counts are per reference, as a browser draws them: a node DEFed once and USEd three times
// counts 4 in "nodes" and 1 in "unique_nodes". VRML97 type names are reported without Coin's
// "VRML" prefix ("IndexedFaceSet", not "VRMLIndexedFaceSet"). `top_level` are the nodes written
// at the top of the file, in order (ROUTE and PROTO statements are not nodes).
//
// Returns {"nodes": {type: n}, "unique_nodes": {type: n}, "top_level": [type...],
//          "defs": {name: {"type": t, "uses": n}}, "indexed_face_sets": [{"def", "faces",
//          "face_sizes", "vertices", "points", "ccw", "solid", "convex", "color",
//          "color_per_vertex"}], "indexed_face_sets_truncated": bool}
nlohmann::json summarize(const std::vector<SoNode*>& top_level);

// The type name a grader sees for a node (see above).
std::string vrml_type_name(const SoNode* node);

}  // namespace glgrade::vrml
