#pragma once
// A node named in a case file: an index, "start", "end" (or "tip") and, for models that
// allow it, a point [x, y, z] (the node there). One reader for the 2D and 3D cases, so the
// two give the same errors for the same mistakes.
#include <functional>
#include <string>

#include <toml++/toml.h>

#include "slidebeam/base/error.hpp"
#include "slidebeam/io/suggest.hpp"
#include "slidebeam/io/toml_reader.hpp"

namespace slidebeam::io {

struct NodeNaming {
  int count = 0;  ///< nodes 0 .. count - 1
  int start = 0;  ///< the node "start" names
  int end = 0;    ///< the node "end" / "tip" names
  /// The node at a point [x, y, z] (throws naming the field when there is none); empty:
  /// points are not accepted.
  std::function<int(const TableReader&, const std::string&)> at_point;
};

inline int read_node_ref(const TableReader& r, const std::string& key, const NodeNaming& n) {
  const bool points = static_cast<bool>(n.at_point);
  const toml::node* node = r.node(key);
  if (!node)
    throw InputError(r.field(key), points ? "is required (a node index, \"start\"/\"end\" or a point [x, y, z])"
                                          : "is required (a node index, or \"start\"/\"end\")");
  if (auto s = node->value_exact<std::string>()) {
    if (*s == "start") return n.start;
    if (*s == "end" || *s == "tip") return n.end;
    throw InputError(r.field(key), "unknown node name '" + *s + "'" + did_you_mean(*s, {"start", "end", "tip"}) +
                                       (points ? "; use an index, start/end or a point [x, y, z]" : "; use an index or start/end"));
  }
  if (auto i = node->value_exact<int64_t>()) {
    if (*i < 0 || *i >= n.count)
      throw InputError(r.field(key), "node " + std::to_string(*i) + " does not exist (the mesh has nodes 0.." + std::to_string(n.count - 1) + ")");
    return static_cast<int>(*i);
  }
  if (points && node->is_array()) return n.at_point(r, key);
  throw InputError(r.field(key), points ? "must be a node index, \"start\"/\"end\" or a point [x, y, z], got " + TableReader::describe(*node)
                                        : "must be a node index or \"start\"/\"end\", got " + TableReader::describe(*node));
}

}  // namespace slidebeam::io
