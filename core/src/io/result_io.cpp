// The tsep-result document (CONTRACT.md section 4). Parts appear by name, never by index.
#include <nlohmann/json.hpp>
#include <string>

#include "tsep/error.hpp"
#include "tsep/query.hpp"
#include "tsep/version.hpp"

namespace tsep {

const char* to_string(Query q) {
  switch (q) {
    case Query::kSingle:
      return "single";
    case Query::kOneshot:
      return "oneshot";
    case Query::kSequence:
      return "sequence";
    case Query::kDisassemble:
      return "disassemble";
    case Query::kExpand:
      return "expand";
    case Query::kOverlap:
      return "overlap";
  }
  return "unknown";
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kSeparable:
      return "separable";
    case Verdict::kNotSeparable:
      return "not_separable";
    case Verdict::kUndecided:
      return "undecided";
  }
  return "unknown";
}

const char* to_string(SearchOrder o) {
  switch (o) {
    case SearchOrder::kDepthFirst:
      return "depth_first";
    case SearchOrder::kNearCurrent:
      return "h";
    case SearchOrder::kNearInitial:
      return "h0";
    case SearchOrder::kCounters:
      return "counters";
    case SearchOrder::kActiveParts:
      return "active";
  }
  return "depth_first";
}

const char* to_string(VisitedStore v) { return v == VisitedStore::kTrie ? "trie" : "hash"; }

std::optional<SearchOrder> search_order_from_string(const std::string& name) {
  for (SearchOrder o :
       {SearchOrder::kDepthFirst, SearchOrder::kNearCurrent, SearchOrder::kNearInitial,
        SearchOrder::kCounters, SearchOrder::kActiveParts}) {
    if (name == to_string(o)) return o;
  }
  return std::nullopt;
}

std::optional<VisitedStore> visited_store_from_string(const std::string& name) {
  if (name == "hash") return VisitedStore::kHash;
  if (name == "trie") return VisitedStore::kTrie;
  return std::nullopt;
}

namespace {

using ojson = nlohmann::ordered_json;

// A result that refers to a part the assembly does not have is a bug of the query, not input.
const std::string& part_name(const Assembly& assembly, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= assembly.parts.size()) {
    throw InternalError("result refers to part " + std::to_string(index) + " of " +
                        std::to_string(assembly.parts.size()));
  }
  return assembly.parts[index].name;
}

ojson plan_json(const Assembly& assembly, const Plan& plan) {
  ojson steps = ojson::array();
  for (const PlanStep& step : plan.steps) {
    ojson moves = ojson::array();
    for (const Move& m : step.moves) {
      ojson move;
      move["part"] = part_name(assembly, m.part);
      move["translation"] = m.translation;
      moves.push_back(std::move(move));
    }
    ojson s;
    s["moves"] = std::move(moves);
    steps.push_back(std::move(s));
  }
  ojson j;
  j["steps"] = std::move(steps);
  return j;
}

// {"parts", "verdict", "plan", "children"} (CONTRACT.md section 4); plan null without one.
ojson disassembly_json(const Assembly& assembly, const DisassemblyNode& n) {
  ojson j;
  ojson parts = ojson::array();
  for (int p : n.parts) parts.push_back(part_name(assembly, p));
  j["parts"] = std::move(parts);
  j["verdict"] = to_string(n.verdict);
  j["plan"] = n.plan.steps.empty() ? ojson(nullptr) : plan_json(assembly, n.plan);
  ojson children = ojson::array();
  for (const DisassemblyNode& c : n.children) children.push_back(disassembly_json(assembly, c));
  j["children"] = std::move(children);
  return j;
}

// The "overlap" field (CONTRACT.md section 4, docs/overlap.md): total and max null when no
// plan within the bound was found.
ojson overlap_json(const Assembly& assembly, const OverlapSummary& o) {
  ojson j;
  j["total"] = o.found ? ojson(o.total) : ojson(nullptr);
  j["max"] = o.found ? ojson(o.max) : ojson(nullptr);
  ojson pairs = ojson::array();
  for (const PairOverlap& p : o.pairs) {
    ojson pj;
    pj["parts"] = ojson::array({part_name(assembly, p.a), part_name(assembly, p.b)});
    pj["amount"] = p.amount;
    pj["step"] = p.step;
    ojson contacts = ojson::array();
    for (const OverlapContact& c : p.contacts) {
      ojson cj;
      cj["depth"] = c.depth;
      cj["step"] = c.step;
      cj["direction"] = c.direction;
      contacts.push_back(std::move(cj));
    }
    pj["contacts"] = std::move(contacts);
    ojson features = ojson::array();
    for (const OverlapFeature& f : p.features) {
      ojson fj;
      fj["part"] = part_name(assembly, f.part);
      fj["kind"] = f.kind;
      fj["index"] = f.index;
      fj["face"] = f.face >= 1 ? ojson(f.face) : ojson(nullptr);
      fj["points"] = f.points;
      features.push_back(std::move(fj));
    }
    pj["features"] = std::move(features);
    pairs.push_back(std::move(pj));
  }
  j["pairs"] = std::move(pairs);
  j["contact_max"] = o.found ? ojson(o.contact_max) : ojson(nullptr);
  j["least_contact_max"] = o.found ? ojson(o.least_contact_max) : ojson(nullptr);
  j["bound"] = o.bound;
  j["minimal"] = o.minimal;
  j["lower"] = o.lower;
  j["resolution"] = o.resolution;
  j["searches"] = o.searches;
  return j;
}

}  // namespace

std::string result_json(const Assembly& assembly, const QueryResult& result) {
  ojson j;
  j["schema"] = "tsep-result";
  j["schema_version"] = 1;
  j["tool_version"] = kVersionString;
  j["query"] = to_string(result.query);
  j["dimension"] = assembly.dimension;
  ojson parts = ojson::array();
  for (const Part& p : assembly.parts) parts.push_back(p.name);
  j["parts"] = std::move(parts);
  j["verdict"] = to_string(result.verdict);
  j["reason"] = result.reason.empty() ? ojson(nullptr) : ojson(result.reason);
  ojson groups = ojson::array();
  for (const auto& g : result.groups) {
    ojson names = ojson::array();
    for (int i : g) names.push_back(part_name(assembly, i));
    groups.push_back(std::move(names));
  }
  j["groups"] = std::move(groups);
  // A separable answer always carries its plan, even an empty one (parts already apart); the
  // other verdicts have none unless a query shows a partial motion (overlap).
  if (result.plan.steps.empty() && result.verdict != Verdict::kSeparable) {
    j["plan"] = nullptr;
  } else {
    j["plan"] = plan_json(assembly, result.plan);
  }
  if (result.velocities.empty()) {
    j["velocities"] = nullptr;
  } else {
    if (result.velocities.size() != assembly.parts.size()) {
      throw InternalError("result has " + std::to_string(result.velocities.size()) +
                          " velocities for " + std::to_string(assembly.parts.size()) + " parts");
    }
    ojson v = ojson::object();
    for (std::size_t i = 0; i < assembly.parts.size(); ++i)
      v[assembly.parts[i].name] = result.velocities[i];
    j["velocities"] = std::move(v);
  }
  j["hands"] = result.hands < 0 ? ojson(nullptr) : ojson(result.hands);
  // --min-hands: whether `hands` is the proven minimum (false: a limit stopped the proof).
  j["hands_minimal"] = result.hands_minimal < 0 ? ojson(nullptr) : ojson(result.hands_minimal == 1);
  j["disassembly"] =
      result.disassembly ? disassembly_json(assembly, *result.disassembly) : ojson(nullptr);
  j["overlap"] = result.overlap ? overlap_json(assembly, *result.overlap) : ojson(nullptr);
  j["verified"] = result.verified;
  ojson stats;
  stats["cells"] = result.stats.cells;
  stats["door_tests"] = result.stats.door_tests;
  stats["visited"] = result.stats.visited;
  stats["unboundedness_tests"] = result.stats.unboundedness_tests;
  stats["lp_solves"] = result.stats.lp_solves;
  stats["seconds"] = result.stats.seconds;
  if (result.query == Query::kOneshot) {
    stats["disjunctions"] = result.stats.disjunctions;
    stats["disjunctions_left"] = result.stats.disjunctions_left;
  }
  j["stats"] = std::move(stats);
  // Part names from CAD files need not be valid UTF-8: replace bad bytes instead of throwing.
  return j.dump(-1, ' ', false, ojson::error_handler_t::replace);
}

}  // namespace tsep
