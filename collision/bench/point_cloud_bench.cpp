// PointCloudIndex query cost against brute force on the same cloud: n balls uniform in
// [-1, 1]^3 with radii uniform in [0.002, 0.03) (the test's cloud), and spheres centred uniformly
// in [-1.2, 1.2]^3 with radii uniform in [0, 0.06):
//   Index/<n>       PointCloudIndex::intersectsSphere on the mixed queries
//   BruteForce/<n>  intersectsSphereBruteForce (every slot in order, early exit) on the same
//   *Free/<n>       the queries that miss only (no early exit: the worst case for brute force)
//   Build/<n>       constructing the index
// Counter: hit = fraction of queries that overlap a ball.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>

#include "lesplan/collision/point_cloud_index.h"
#include "lesplan/core/rng.h"

namespace {

using namespace lesplan;

struct Query {
  float x, y, z, r;
};

struct Fixture {
  PointCloud cloud;
  std::unique_ptr<PointCloudIndex> index;
  std::vector<Query> mixed, free;
};

Fixture& fixture(std::size_t n) {
  static std::map<std::size_t, Fixture> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Fixture f;
  Rng rng(20240611);
  for (std::size_t i = 0; i < n; ++i) {
    f.cloud.points.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    f.cloud.radii.push_back(rng.uniform(0.002, 0.03));
  }
  f.index = std::make_unique<PointCloudIndex>(f.cloud);
  while (f.mixed.size() < 4096 || f.free.size() < 4096) {
    const Query q{
        static_cast<float>(rng.uniform(-1.2, 1.2)), static_cast<float>(rng.uniform(-1.2, 1.2)),
        static_cast<float>(rng.uniform(-1.2, 1.2)), static_cast<float>(rng.uniform(0, 0.06))};
    if (f.mixed.size() < 4096) f.mixed.push_back(q);
    if (f.free.size() < 4096 && !f.index->intersectsSphere(q.x, q.y, q.z, q.r)) f.free.push_back(q);
  }
  return cache.emplace(n, std::move(f)).first->second;
}

void query(benchmark::State& st, bool bruteForce, bool freeOnly) {
  Fixture& f = fixture(static_cast<std::size_t>(st.range(0)));
  const std::vector<Query>& queries = freeOnly ? f.free : f.mixed;
  std::size_t i = 0, hits = 0;
  for (auto _ : st) {
    const Query& q = queries[i++ % queries.size()];
    const bool hit = bruteForce ? f.index->intersectsSphereBruteForce(q.x, q.y, q.z, q.r)
                                : f.index->intersectsSphere(q.x, q.y, q.z, q.r);
    hits += hit ? 1 : 0;
    benchmark::DoNotOptimize(hit);
  }
  st.counters["hit"] = static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(i, 1));
}

void build(benchmark::State& st) {
  Fixture& f = fixture(static_cast<std::size_t>(st.range(0)));
  for (auto _ : st) {
    PointCloudIndex index(f.cloud);
    benchmark::DoNotOptimize(index.numPoints());
  }
}

}  // namespace

BENCHMARK_CAPTURE(query, Index, false, false)->Arg(20000)->Arg(200000);
BENCHMARK_CAPTURE(query, BruteForce, true, false)->Arg(20000)->Arg(200000);
BENCHMARK_CAPTURE(query, IndexFree, false, true)->Arg(20000)->Arg(200000);
BENCHMARK_CAPTURE(query, BruteForceFree, true, true)->Arg(20000)->Arg(200000);
BENCHMARK(build)->Arg(20000)->Arg(200000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
