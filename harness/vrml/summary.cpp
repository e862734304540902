#include "summary.h"

#include <Inventor/SbVec3f.h>
#include <Inventor/SoType.h>
#include <Inventor/VRMLnodes/SoVRMLCoordinate.h>
#include <Inventor/VRMLnodes/SoVRMLIndexedFaceSet.h>
#include <Inventor/fields/SoField.h>
#include <Inventor/fields/SoMFNode.h>
#include <Inventor/fields/SoMFVec3f.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/lists/SoFieldList.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace glgrade::vrml {
namespace {

using nlohmann::json;

// A student file is small; these bounds only stop a generated or hostile file from turning the
// trace into megabytes of JSON.
constexpr size_t kMaxFaceSets = 64;
constexpr size_t kMaxFaceSizes = 256;
constexpr int kMaxDepth = 256;

// The nodes a node refers to, in file order. VRML97 nodes keep children in node-valued fields
// (Shape.geometry, Transform.children, Appearance.material ...); Coin mirrors some of those into
// SoGroup's child list too, so the fields win when a node has any, and the child list is used
// only for Inventor / VRML 1.0 groups. Event-only fields (addChildren ...) are not structure.
std::vector<SoNode*> references(SoNode* node) {
  std::vector<SoNode*> out;
  bool has_node_fields = false;
  SoFieldList fields;
  node->getFields(fields);
  for (int i = 0; i < fields.getLength(); ++i) {
    SoField* f = fields[i];
    int kind = f->getFieldType();
    if (kind == SoField::EVENTIN_FIELD || kind == SoField::EVENTOUT_FIELD) continue;
    if (f->isOfType(SoSFNode::getClassTypeId())) {
      has_node_fields = true;
      if (SoNode* n = static_cast<SoSFNode*>(f)->getValue()) out.push_back(n);
    } else if (f->isOfType(SoMFNode::getClassTypeId())) {
      has_node_fields = true;
      auto* mf = static_cast<SoMFNode*>(f);
      for (int k = 0; k < mf->getNum(); ++k)
        if (SoNode* n = (*mf)[k]) out.push_back(n);
    }
  }
  if (!has_node_fields && node->isOfType(SoGroup::getClassTypeId())) {
    auto* g = static_cast<SoGroup*>(node);
    for (int k = 0; k < g->getNumChildren(); ++k) out.push_back(g->getChild(k));
  }
  return out;
}

// Which way each face turns, for lab 1's lesson that vertex order decides the front of a
// polygon: a face is outward when its normal (Newell's, from the vertex order, flipped for
// ccw FALSE) points away from the centre of the face set's vertices, inward when it points
// towards it. For a convex solid (the cube, the pyramid, the prism) inward faces are those seen
// from behind, culled when the node is solid. A twisted or flat face (no area), or one whose
// plane passes through the centre, is neither.
struct Orientation {
  int outward = 0, inward = 0;
};

Orientation orientation(const SoMFInt32& coord_index, const SoMFVec3f& point, bool ccw) {
  std::vector<std::vector<SbVec3f>> faces(1);
  SbVec3f centre(0, 0, 0);
  std::set<int32_t> used;
  for (int i = 0; i < coord_index.getNum(); ++i) {
    const int32_t v = coord_index[i];
    if (v < 0) {
      if (!faces.back().empty()) faces.emplace_back();
    } else if (v < point.getNum()) {
      faces.back().push_back(point[v]);
      if (used.insert(v).second) centre += point[v];
    }
  }
  Orientation o;
  if (used.empty()) return o;
  centre /= static_cast<float>(used.size());
  for (const std::vector<SbVec3f>& f : faces) {
    if (f.size() < 3) continue;
    SbVec3f n(0, 0, 0), mid(0, 0, 0);
    float longest = 0;
    for (size_t k = 0; k < f.size(); ++k) {
      const SbVec3f &a = f[k], &b = f[(k + 1) % f.size()];
      n += SbVec3f((a[1] - b[1]) * (a[2] + b[2]), (a[2] - b[2]) * (a[0] + b[0]),
                   (a[0] - b[0]) * (a[1] + b[1]));
      mid += a;
      longest = std::max(longest, (b - a).sqrLength());
    }
    mid /= static_cast<float>(f.size());
    if (!ccw) n = -n;
    const SbVec3f out = mid - centre;
    // |n| is twice the area: below 2 % of the longest edge squared the face has no real area.
    if (n.length() < 0.02f * longest || out.length() == 0) continue;
    const float cosine = n.dot(out) / (n.length() * out.length());
    if (cosine > 0.05f) ++o.outward;
    if (cosine < -0.05f) ++o.inward;
  }
  return o;
}

json face_set(SoNode* node, const SoMFInt32& coord_index, const json& points) {
  json j;
  j["def"] = node->getName().getLength() ? json(node->getName().getString()) : json(nullptr);
  int faces = 0, current = 0;
  std::set<int32_t> used;
  json sizes = json::array();
  auto close_face = [&] {
    if (current > 0) {
      ++faces;
      if (sizes.size() < kMaxFaceSizes) sizes.push_back(current);
    }
    current = 0;
  };
  for (int i = 0; i < coord_index.getNum(); ++i) {
    int32_t v = coord_index[i];
    if (v < 0) {
      close_face();
    } else {
      ++current;
      used.insert(v);
    }
  }
  close_face();  // the last face may omit its -1, as cub.wrl in the lab manual does
  j["faces"] = faces;
  j["face_sizes"] = sizes;
  j["vertices"] = used.size();  // distinct coordinates the faces use
  j["points"] = points;         // coordinates the node carries (VRML97 only)
  return j;
}

json describe_face_set(SoNode* node) {
  if (node->isOfType(SoVRMLIndexedFaceSet::getClassTypeId())) {
    auto* ifs = static_cast<SoVRMLIndexedFaceSet*>(node);
    json points = nullptr;
    SoNode* coord = ifs->coord.getValue();
    if (coord && coord->isOfType(SoVRMLCoordinate::getClassTypeId()))
      points = static_cast<SoVRMLCoordinate*>(coord)->point.getNum();
    json j = face_set(node, ifs->coordIndex, points);
    j["outward_faces"] = j["inward_faces"] = nullptr;
    if (coord && coord->isOfType(SoVRMLCoordinate::getClassTypeId())) {
      const Orientation o = orientation(
          ifs->coordIndex, static_cast<SoVRMLCoordinate*>(coord)->point, ifs->ccw.getValue());
      j["outward_faces"] = o.outward;
      j["inward_faces"] = o.inward;
    }
    j["ccw"] = static_cast<bool>(ifs->ccw.getValue());
    j["solid"] = static_cast<bool>(ifs->solid.getValue());
    j["convex"] = static_cast<bool>(ifs->convex.getValue());
    j["color"] = ifs->color.getValue() != nullptr;
    j["color_per_vertex"] = static_cast<bool>(ifs->colorPerVertex.getValue());
    return j;
  }
  auto* ifs = static_cast<SoIndexedFaceSet*>(node);
  json j = face_set(node, ifs->coordIndex, nullptr);  // VRML 1.0: coordinates live in the state
  j["outward_faces"] = j["inward_faces"] = nullptr;
  return j;
}

struct Walk {
  std::map<std::string, int> nodes, unique_nodes;
  std::map<std::string, json> defs;
  std::set<SoNode*> seen;
  json face_sets = json::array();
  bool truncated = false;

  void visit(SoNode* node, int depth) {
    if (depth > kMaxDepth) return;  // USE cannot form cycles, but a PROTO expansion might
    std::string type = vrml_type_name(node);
    ++nodes[type];
    bool first = seen.insert(node).second;
    std::string def = node->getName().getString();
    if (!def.empty()) {
      json& d = defs[def];
      if (first) {
        if (d.is_null()) d = {{"type", type}, {"uses", 0}};
      } else {
        d["uses"] = d["uses"].get<int>() + 1;
      }
    }
    if (!first) {
      // A USEd subtree is drawn again, so its nodes count again, but its face sets are the
      // same data and are listed once.
      for (SoNode* child : references(node)) count_again(child, depth + 1);
      return;
    }
    ++unique_nodes[type];
    if (node->isOfType(SoVRMLIndexedFaceSet::getClassTypeId()) ||
        node->isOfType(SoIndexedFaceSet::getClassTypeId())) {
      if (face_sets.size() < kMaxFaceSets)
        face_sets.push_back(describe_face_set(node));
      else
        truncated = true;
    }
    for (SoNode* child : references(node)) visit(child, depth + 1);
  }

  void count_again(SoNode* node, int depth) {
    if (depth > kMaxDepth) return;
    ++nodes[vrml_type_name(node)];
    for (SoNode* child : references(node)) count_again(child, depth + 1);
  }
};

}  // namespace

std::string vrml_type_name(const SoNode* node) {
  std::string name = node->getTypeId().getName().getString();
  if (name.size() > 4 && name.compare(0, 4, "VRML") == 0) name.erase(0, 4);
  return name;
}

json summarize(const std::vector<SoNode*>& top_level) {
  Walk w;
  json top = json::array();
  for (SoNode* n : top_level) {
    top.push_back(vrml_type_name(n));
    w.visit(n, 0);
  }
  json defs = json::object();
  for (auto& [k, v] : w.defs) defs[k] = v;
  return {{"nodes", w.nodes},
          {"unique_nodes", w.unique_nodes},
          {"top_level", top},
          {"defs", defs},
          {"indexed_face_sets", w.face_sets},
          {"indexed_face_sets_truncated", w.truncated}};
}

}  // namespace glgrade::vrml
