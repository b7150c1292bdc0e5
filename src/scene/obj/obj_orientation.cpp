// Repairs of the polygon soup real OBJ files are: repeated faces and inconsistent winding.
// Runs after the indices are checked, so every position index is valid.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <numeric>

#include <glm/geometric.hpp>

#include "scene/obj/obj_model.h"

namespace radlab {
namespace {

std::uint32_t bits_of(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

bool less_position(const glm::vec3& a, const glm::vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// The corner a polygon's canonical rotation starts at: the one at the smallest position.
std::size_t canonical_start(const ObjModel& m, const ObjPolygon& p) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < p.count; ++k) {
    if (less_position(m.positions[m.corners[p.first + k].position],
                      m.positions[m.corners[p.first + best].position])) {
      best = k;
    }
  }
  return best;
}

const glm::vec3& corner_position(const ObjModel& m, const ObjPolygon& p, std::size_t start,
                                 std::size_t k) {
  return m.positions[m.corners[p.first + (start + k) % p.count].position];
}

std::uint64_t polygon_hash(const ObjModel& m, const ObjPolygon& p) {
  const std::size_t start = canonical_start(m, p);
  std::uint64_t h = 0xcbf29ce484222325ull ^ p.count;
  for (std::size_t k = 0; k < p.count; ++k) {
    const glm::vec3& v = corner_position(m, p, start, k);
    for (float c : {v.x, v.y, v.z}) h = (h ^ bits_of(c + 0.0f)) * 0x100000001b3ull;
  }
  return h;
}

bool same_polygon(const ObjModel& m, const ObjPolygon& a, const ObjPolygon& b) {
  if (a.count != b.count) return false;
  const std::size_t sa = canonical_start(m, a), sb = canonical_start(m, b);
  for (std::size_t k = 0; k < a.count; ++k) {
    if (corner_position(m, a, sa, k) != corner_position(m, b, sb, k)) return false;
  }
  return true;
}

// Newell's normal: the polygon's area vector, well defined for non-planar polygons.
glm::vec3 newell_normal(const ObjModel& m, const ObjPolygon& p) {
  glm::dvec3 n(0.0);
  for (std::size_t k = 0; k < p.count; ++k) {
    const glm::dvec3 a(m.positions[m.corners[p.first + k].position]);
    const glm::dvec3 b(m.positions[m.corners[p.first + (k + 1) % p.count].position]);
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return glm::vec3(n);
}

bool has_all_normals(const ObjModel& m, const ObjPolygon& p) {
  for (std::size_t k = 0; k < p.count; ++k) {
    if (m.corners[p.first + k].normal < 0) return false;
  }
  return true;
}

void reverse(ObjModel* m, const ObjPolygon& p) {
  std::reverse(m->corners.begin() + static_cast<std::ptrdiff_t>(p.first),
               m->corners.begin() + static_cast<std::ptrdiff_t>(p.first + p.count));
}

// Union-find over polygons that also keeps each one's winding relative to its root's.
class ParityForest {
 public:
  explicit ParityForest(std::size_t n) : parent_(n), flipped_(n, 0) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }

  // The root of i, and in *flip whether i is wound against it.
  std::size_t find(std::size_t i, std::uint8_t* flip) {
    std::uint8_t parity = 0;
    std::size_t root = i;
    while (parent_[root] != root) {
      parity ^= flipped_[root];
      root = parent_[root];
    }
    // Path compression, keeping each node's parity to the root.
    std::uint8_t along = parity;
    while (parent_[i] != root) {
      const std::size_t next = parent_[i];
      const std::uint8_t own = flipped_[i];
      parent_[i] = root;
      flipped_[i] = along;
      along ^= own;
      i = next;
    }
    *flip = parity;
    return root;
  }

  // Records that a and b are wound against each other (`against`) or alike; a contradiction
  // (a non-orientable or badly broken surface) is ignored.
  void join(std::size_t a, std::size_t b, std::uint8_t against) {
    std::uint8_t fa, fb;
    const std::size_t ra = find(a, &fa), rb = find(b, &fb);
    if (ra == rb) return;
    parent_[rb] = ra;
    flipped_[rb] = fa ^ fb ^ against;
  }

 private:
  std::vector<std::size_t> parent_;
  std::vector<std::uint8_t> flipped_;
};

// One id for each distinct position, shared by equal ones.
std::vector<std::uint32_t> point_ids(const ObjModel& m) {
  std::vector<std::uint32_t> order(m.positions.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto key = [&](std::uint32_t i) {
    const glm::vec3& v = m.positions[i];
    return std::array<std::uint32_t, 3>{bits_of(v.x + 0.0f), bits_of(v.y + 0.0f),
                                        bits_of(v.z + 0.0f)};
  };
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> id(m.positions.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    id[order[k]] = k > 0 && key(order[k]) == key(order[k - 1]) ? id[order[k - 1]] : order[k];
  }
  return id;
}

struct EdgeUse {
  std::uint64_t edge;   // its two position indices, smaller first
  std::uint32_t group;  // polygons connect only within their group
  std::size_t polygon;
  bool forward;  // walked from the smaller index to the larger
};

}  // namespace

std::size_t drop_repeated_polygons(ObjModel* model) {
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(model->polygons.size());
  for (std::size_t i = 0; i < keyed.size(); ++i)
    keyed[i] = {polygon_hash(*model, model->polygons[i]), i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<char> repeated(model->polygons.size(), 0);
  for (std::size_t run = 0; run < keyed.size();) {
    std::size_t end = run + 1;
    while (end < keyed.size() && keyed[end].first == keyed[run].first) ++end;
    for (std::size_t a = run; a < end; ++a) {
      if (repeated[keyed[a].second]) continue;
      for (std::size_t b = a + 1; b < end; ++b) {
        if (!repeated[keyed[b].second] && same_polygon(*model, model->polygons[keyed[a].second],
                                                       model->polygons[keyed[b].second])) {
          repeated[keyed[b].second] = 1;  // the later one, as sorting keeps index order
        }
      }
    }
    run = end;
  }
  std::size_t dropped = 0;
  std::vector<ObjPolygon> kept;
  kept.reserve(model->polygons.size());
  for (std::size_t i = 0; i < model->polygons.size(); ++i) {
    if (repeated[i])
      ++dropped;
    else
      kept.push_back(model->polygons[i]);
  }
  model->polygons = std::move(kept);
  return dropped;
}

std::size_t orient_polygons(ObjModel* model) {
  const std::size_t n = model->polygons.size();
  std::size_t turned = 0;
  // Polygons with normals at every corner face the way those say.
  std::vector<char> anchored(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const ObjPolygon& p = model->polygons[i];
    if (!has_all_normals(*model, p)) continue;
    glm::vec3 sum(0.0f);
    for (std::size_t k = 0; k < p.count; ++k)
      sum += model->normals[model->corners[p.first + k].normal];
    const float agreement = glm::dot(newell_normal(*model, p), sum);
    if (!std::isfinite(agreement)) continue;  // broken normals: flat ones replace them later
    anchored[i] = 1;
    if (agreement < 0.0f) {
      reverse(model, p);
      ++turned;
    }
  }

  // The others follow their neighbours: polygons sharing an edge are wound alike when they
  // walk it in opposite directions. Corners meet where their positions are equal, whether or
  // not the file shares the vertex.
  const std::vector<std::uint32_t> point = point_ids(*model);
  std::vector<EdgeUse> uses;
  for (std::size_t i = 0; i < n; ++i) {
    const ObjPolygon& p = model->polygons[i];
    for (std::size_t k = 0; k < p.count; ++k) {
      const std::uint32_t a = point[model->corners[p.first + k].position];
      const std::uint32_t b = point[model->corners[p.first + (k + 1) % p.count].position];
      if (a == b) continue;
      const std::uint64_t edge =
          a < b ? (std::uint64_t{a} << 32 | b) : (std::uint64_t{b} << 32 | a);
      uses.push_back({edge, static_cast<std::uint32_t>(p.group), i, a < b});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.edge != y.edge ? x.edge < y.edge : x.group < y.group;
  });
  ParityForest forest(n);
  for (std::size_t run = 0; run < uses.size();) {
    std::size_t end = run + 1;
    while (end < uses.size() && uses[end].edge == uses[run].edge &&
           uses[end].group == uses[run].group) {
      ++end;
    }
    for (std::size_t k = run + 1; k < end; ++k) {
      forest.join(uses[run].polygon, uses[k].polygon, uses[run].forward == uses[k].forward ? 1 : 0);
    }
    run = end;
  }

  // Each connected set takes the winding its anchored polygons vote for, or, with none, the
  // one most of its polygons already have.
  std::vector<std::int64_t> anchored_votes(n, 0), votes(n, 0);
  std::vector<std::uint8_t> parity(n);
  std::vector<std::size_t> root(n);
  for (std::size_t i = 0; i < n; ++i) {
    root[i] = forest.find(i, &parity[i]);
    // A polygon as wound now votes that its root's winding is `parity` (0: the root's own).
    const std::int64_t vote = parity[i] ? -1 : 1;
    (anchored[i] ? anchored_votes : votes)[root[i]] += vote;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (anchored[i]) continue;
    const std::int64_t say =
        anchored_votes[root[i]] != 0 ? anchored_votes[root[i]] : votes[root[i]];
    // The root's winding wins with a non-negative say; a polygon wound against it turns.
    const bool root_wins = say >= 0;
    if (parity[i] == (root_wins ? 1 : 0)) {
      reverse(model, model->polygons[i]);
      ++turned;
    }
  }
  return turned;
}

}  // namespace radlab
