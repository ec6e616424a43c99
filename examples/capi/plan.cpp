// A C++ client of libtsep (docs/capi.md): the C handles held by std::unique_ptr, errors as
// exceptions, and the disassembly tree of an assembly file printed group by group.
//
//   plan FILE
//
// Exit status: 0 separable, 1 not separable, 2 undecided, 3 an error.
#include <tsep/tsep.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Destroy {
  void operator()(tsep_context* p) const { tsep_context_destroy(p); }
  void operator()(tsep_assembly* p) const { tsep_assembly_destroy(p); }
  void operator()(tsep_result* p) const { tsep_result_destroy(p); }
};
using Context = std::unique_ptr<tsep_context, Destroy>;
using AssemblyPtr = std::unique_ptr<tsep_assembly, Destroy>;
using Result = std::unique_ptr<tsep_result, Destroy>;

void check(int32_t status, const char* what) {
  if (status != TSEP_OK) {
    throw std::runtime_error(std::string(what) + ": " + tsep_status_string(status) + ": " +
                             tsep_last_error_message());
  }
}

std::string part_name(const tsep_assembly* a, int32_t i) {
  std::size_t length = 0;
  check(tsep_assembly_part_name(&length, nullptr, 0, a, i), "part name");
  std::string name(length, '\0');
  check(tsep_assembly_part_name(&length, name.data(), length + 1, a, i), "part name");
  return name;
}

const char* verdict_name(int32_t v) {
  return v == TSEP_VERDICT_SEPARABLE       ? "separable"
         : v == TSEP_VERDICT_NOT_SEPARABLE ? "not separable"
                                           : "undecided";
}

// Node `node` of the disassembly tree and its subtree, indented by depth.
void print_node(const tsep_result* r, const tsep_assembly* a, int32_t node, int depth) {
  tsep_node_info info{};
  info.struct_size = sizeof info;
  check(tsep_result_node_info(&info, r, node), "node");
  std::vector<int32_t> parts(static_cast<std::size_t>(info.part_count));
  int32_t count = 0;
  check(tsep_result_node_parts(&count, parts.data(), info.part_count, r, node), "node parts");
  std::string names;
  for (int32_t p : parts) names += (names.empty() ? "" : ", ") + part_name(a, p);
  std::printf("%*s{%s}: %s\n", 2 * depth, "", names.c_str(), verdict_name(info.verdict));
  for (int32_t s = 0; s < info.step_count; ++s) {
    int32_t moves = 0;
    check(tsep_result_node_step_move_count(&moves, r, node, s), "moves");
    for (int32_t m = 0; m < moves; ++m) {
      int32_t part = -1;
      double t[3] = {0, 0, 0};
      check(tsep_result_node_step_move(&part, t, 3, r, node, s, m), "move");
      int32_t dim = 0;
      check(tsep_result_dimension(&dim, r), "dimension");
      std::string v = std::to_string(t[0]) + ", " + std::to_string(t[1]);
      if (dim == 3) v += ", " + std::to_string(t[2]);
      std::printf("%*s  step %d: %s by (%s)\n", 2 * depth, "", s + 1, part_name(a, part).c_str(),
                  v.c_str());
    }
  }
  for (int32_t c = 0; c < info.child_count; ++c) {
    int32_t child = -1;
    check(tsep_result_node_child(&child, r, node, c), "child");
    print_node(r, a, child, depth + 1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: plan FILE\n");
    return 3;
  }
  try {
    tsep_context* c = nullptr;
    check(tsep_context_create(&c), "context");
    const Context context(c);
    tsep_assembly* a = nullptr;
    check(tsep_assembly_load_file(&a, context.get(), argv[1]), argv[1]);
    const AssemblyPtr assembly(a);
    tsep_query_options options;
    check(tsep_query_options_init(&options, sizeof options), "options");
    options.query = TSEP_QUERY_DISASSEMBLE;
    tsep_result* r = nullptr;
    check(tsep_assembly_check(&r, assembly.get(), &options), "check");
    const Result result(r);  // destroyed before the assembly and the context
    int32_t verdict = -1;
    check(tsep_result_verdict(&verdict, result.get()), "verdict");
    int32_t nodes = 0;
    check(tsep_result_node_count(&nodes, result.get()), "nodes");
    if (nodes > 0) print_node(result.get(), assembly.get(), 0, 0);
    std::printf("%s\n", verdict_name(verdict));
    return verdict == TSEP_VERDICT_SEPARABLE ? 0 : verdict == TSEP_VERDICT_NOT_SEPARABLE ? 1 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plan: %s\n", e.what());
    return 3;
  }
}
