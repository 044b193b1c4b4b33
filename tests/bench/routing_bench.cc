// Routing benchmark: generated buildings of 1, 10 and 50 storeys x 200 rooms
// (samples::GridBuilding): graph build time and memory, route query latency (median, p99)
// and throughput, side by side with networkx (GraphML export, same pairs) and pgRouting
// (pgr_dijkstra on the SQL export in a throw-away PostgreSQL), as ratios. Prints a table,
// writes JSON. A benchmark, not a test:
//   build/tests/routing_bench [--storeys 1,10,50] [--rooms 200] [--queries 2000]
//       [--nx-queries 200] [--pg-queries 20] [--json out.json]
// networkx and pgRouting columns are left empty where they are not installed.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "indoorkit/export/export.h"
#include "indoorkit/navmodel/graph.h"
#include "indoorkit/samples/grid.h"

using namespace indoorkit;
using Clock = std::chrono::steady_clock;

namespace {

std::string Run(const std::string& cmd, int* code = nullptr) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  if (code) *code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

double Pct(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1) + 0.5)];
}

// Peak RSS (MB) of a child that builds the model, and of one that also builds the graph.
std::pair<double, double> BuildMemory(int storeys, int rooms) {
  double out[2] = {0, 0};
  for (int with_graph = 0; with_graph < 2; ++with_graph) {
    const pid_t pid = fork();
    if (pid == 0) {
      const Building b = samples::GridBuilding(storeys, rooms);
      if (with_graph) {
        const NavGraph g = BuildNavGraph(b);
        if (g.nodes.empty()) _exit(1);
      }
      _exit(0);
    }
    int status;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    out[with_graph] = ru.ru_maxrss / 1024.0;
  }
  return {out[0], out[1]};
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> storey_list{1, 10, 50};
  int rooms = 200, queries = 2000, nx_queries = 200, pg_queries = 20;
  std::string json_out;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--storeys")) {
      storey_list.clear();
      std::stringstream ss(argv[i + 1]);
      std::string t;
      while (std::getline(ss, t, ',')) storey_list.push_back(std::atoi(t.c_str()));
    } else if (!std::strcmp(argv[i], "--rooms")) rooms = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--queries")) queries = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--nx-queries")) nx_queries = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--pg-queries")) pg_queries = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--json")) json_out = argv[i + 1];
  }
  const auto dir = std::filesystem::temp_directory_path() / ("indoorkit-routing-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const bool have_nx = system("/usr/bin/python3 -c 'import networkx' >/dev/null 2>&1") == 0;
  const std::string harness = std::string(INDOORKIT_SOURCE_DIR) + "/tests/routing/pg_harness.sh";
  const std::string pg = (dir / "pg").string(), port = std::to_string(30000 + getpid() % 20000);
  int pg_code = 1;
  const std::string pg_out = Run(harness + " start " + pg + " " + port, &pg_code);
  const bool have_pg = pg_code == 0;
  if (!have_pg) std::fprintf(stderr, "pgRouting column skipped: %s\n", pg_out.c_str());

  std::printf("routing benchmark: %d rooms per storey, %d queries (networkx %d, pgRouting %d), random room pairs\n",
              rooms, queries, nx_queries, pg_queries);
  std::printf("%8s %8s %8s %9s %9s %9s %10s %10s %10s %10s %9s %10s %9s\n", "storeys", "nodes", "edges", "build s", "router s",
              "graph MB", "median us", "p99 us", "queries/s", "nx med us", "nx ratio", "pg med us", "pg ratio");
  nlohmann::json report = {{"rooms_per_storey", rooms}, {"rows", nlohmann::json::array()}};
  for (int storeys : storey_list) {
    const Building b = samples::GridBuilding(storeys, rooms);
    std::vector<double> builds;
    NavGraph g;
    for (int r = 0; r < 3; ++r) {
      const auto t0 = Clock::now();
      g = BuildNavGraph(b);
      builds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    const auto [model_mb, graph_mb] = BuildMemory(storeys, rooms);
    std::vector<int> anchors;
    for (size_t i = 0; i < g.nodes.size(); ++i)
      if (g.nodes[i].kind == NodeKind::kAnchor) anchors.push_back(static_cast<int>(i));
    std::mt19937 rng(42);
    std::uniform_int_distribution<size_t> pick(0, anchors.size() - 1);
    std::vector<std::pair<int, int>> pairs;
    for (int q = 0; q < queries; ++q) pairs.push_back({anchors[pick(rng)], anchors[pick(rng)]});
    const auto r0 = Clock::now();
    Router router(g);
    const double router_s = std::chrono::duration<double>(Clock::now() - r0).count();
    std::vector<double> lat;
    double sum = 0;
    const auto all0 = Clock::now();
    for (auto [a, c] : pairs) {
      const auto t0 = Clock::now();
      const RouteResult r = router.Route(a, c);
      lat.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      sum += r.length_m;
    }
    const double all_s = std::chrono::duration<double>(Clock::now() - all0).count();
    const double med = Pct(lat, 0.5), p99 = Pct(lat, 0.99);
    double nx_med = 0, pg_med = 0;
    if (have_nx && nx_queries > 0) {
      ExportBuilding(b, "graphml", (dir / "g.graphml").string());
      {
        std::ofstream q(dir / "pairs.txt");
        for (int i = 0; i < std::min<int>(nx_queries, pairs.size()); ++i)
          q << g.nodes[pairs[i].first].id << "\t" << g.nodes[pairs[i].second].id << "\n";
      }
      std::ofstream(dir / "nx.py") << "import sys, time, statistics, networkx as nx\n"
                                       "g = nx.read_graphml(sys.argv[1])\n"
                                       "lat = []\n"
                                       "for line in open(sys.argv[2]):\n"
                                       "    a, b = line.rstrip('\\n').split('\\t')\n"
                                       "    t = time.perf_counter()\n"
                                       "    nx.dijkstra_path(g, a, b, weight='length_m')\n"
                                       "    lat.append((time.perf_counter() - t) * 1e6)\n"
                                       "print(statistics.median(lat))\n";
      nx_med = std::atof(Run("/usr/bin/python3 " + (dir / "nx.py").string() + " " + (dir / "g.graphml").string() + " " +
                             (dir / "pairs.txt").string()).c_str());
    }
    if (have_pg && pg_queries > 0) {
      ExportBuilding(b, "pgrouting", (dir / "g.sql").string());
      Run(harness + " psql " + pg + " " + port + " -f " + (dir / "g.sql").string());
      std::string sql = "CREATE TEMP TABLE pairs (a bigint, b bigint);\nINSERT INTO pairs VALUES ";
      for (int i = 0; i < std::min<int>(pg_queries, pairs.size()); ++i)
        sql += std::string(i ? "," : "") + "(" + std::to_string(pairs[i].first + 1) + "," + std::to_string(pairs[i].second + 1) + ")";
      sql += ";\nCREATE TEMP TABLE lat (us double precision);\n"
             "DO $$ DECLARE r record; t0 timestamptz; BEGIN FOR r IN SELECT * FROM pairs LOOP t0 := clock_timestamp(); "
             "PERFORM * FROM pgr_dijkstra('SELECT id, source, target, cost, reverse_cost FROM indoorkit_edges', r.a, r.b); "
             "INSERT INTO lat VALUES (extract(epoch FROM clock_timestamp() - t0) * 1e6); END LOOP; END $$;\n"
             "SELECT percentile_cont(0.5) WITHIN GROUP (ORDER BY us) FROM lat;\n";
      std::ofstream(dir / "q.sql") << sql;
      pg_med = std::atof(Run(harness + " psql " + pg + " " + port + " -At -f " + (dir / "q.sql").string()).c_str());
    }
    std::printf("%8d %8zu %8zu %9.3f %9.3f %9.1f %10.1f %10.1f %10.0f %10.0f %9.0f %10.0f %9.0f\n", storeys, g.nodes.size(),
                g.edges.size(), Pct(builds, 0.5), router_s, graph_mb - model_mb, med, p99, queries / all_s, nx_med,
                nx_med > 0 ? nx_med / med : 0, pg_med, pg_med > 0 ? pg_med / med : 0);
    report["rows"].push_back({{"storeys", storeys}, {"nodes", g.nodes.size()}, {"edges", g.edges.size()},
                              {"build_s", Pct(builds, 0.5)}, {"router_landmarks_s", router_s}, {"graph_mb", graph_mb - model_mb}, {"peak_mb", graph_mb},
                              {"median_us", med}, {"p99_us", p99}, {"queries_per_s", queries / all_s},
                              {"networkx_median_us", nx_med}, {"networkx_ratio", nx_med > 0 ? nx_med / med : 0},
                              {"pgrouting_median_us", pg_med}, {"pgrouting_ratio", pg_med > 0 ? pg_med / med : 0},
                              {"checksum_m", sum}});
  }
  if (have_pg) Run(harness + " stop " + pg + " " + port);
  std::filesystem::remove_all(dir);
  if (!json_out.empty()) std::ofstream(json_out) << report.dump(2) << "\n";
  return 0;
}
