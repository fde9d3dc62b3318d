#include <gtest/gtest.h>
#include <cstdio>
#include <functional>
#include "scene/import.h"
using namespace tactus::models;
static void dump(const SceneNode& n, int d) {
  printf("%*s[%s] t=(%g %g %g) meshes=%zu\n", d*2, "", n.name.c_str(), n.to_parent[3], n.to_parent[7], n.to_parent[11], n.meshes.size());
  for (auto& c : n.children) dump(c, d+1);
}
TEST(Explore, Dump) {
  const char* env = getenv("MODEL");
  if (!env) return;
  try {
    auto m = import_model(env);
    dump(m.root, 0);
    for (auto& me : m.meshes) { printf("mesh %s v=%zu t=%zu\n", me.name.c_str(), me.vertices.size(), me.triangles.size());
      if (me.triangles.size() < 3) for (auto& t : me.triangles) for (auto k : t) printf("  (%g %g %g)\n", me.vertices[k][0], me.vertices[k][1], me.vertices[k][2]); }
    for (auto& ma : m.materials) printf("mat %s %g %g %g %g\n", ma.name.c_str(), ma.diffuse_rgba[0], ma.diffuse_rgba[1], ma.diffuse_rgba[2], ma.diffuse_rgba[3]);
    printf("dropped %zu\n", m.dropped_triangles);
    auto mm = merged_mesh(m);
    double lo[3]={1e300,1e300,1e300}, hi[3]={-1e300,-1e300,-1e300};
    for (auto& v: mm.vertices) for(int i=0;i<3;++i){lo[i]=std::min(lo[i],v[i]);hi[i]=std::max(hi[i],v[i]);}
    printf("merged v=%zu t=%zu bbox %g %g %g .. %g %g %g\n", mm.vertices.size(), mm.triangles.size(), lo[0],lo[1],lo[2],hi[0],hi[1],hi[2]);
  } catch (std::exception& e) { printf("ERROR: %s\n", e.what()); }
}
