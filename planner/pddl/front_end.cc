// load_task / build_task: files -> text -> AST -> LiftedTask.
#include "planner/pddl/front_end.h"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/pddl/build_context.h"

namespace fleetplan::planner::pddl {

LiftedTask build_task(const ast::Domain& domain, const ast::Problem& problem,
                      const FrontEndOptions& options, std::vector<Diagnostic>* warnings) {
  LiftedTask task;
  BuildContext context(task, options, warnings);
  build_domain(domain, context);
  build_problem(problem, context);
  task.index_objects_by_type();
  spdlog::debug(
      "pddl: {} / {}: {} types, {} objects, {} predicates, {} actions, {} axioms, "
      "{} initial atoms",
      task.domain_name, task.problem_name, task.types.size(), task.objects.size(),
      task.predicates.size(), task.actions.size(), task.axioms.size(), task.init.size());
  return task;
}

LiftedTask build_task(std::string_view domain_text, const std::string& domain_name,
                      std::string_view problem_text, const std::string& problem_name,
                      const FrontEndOptions& options, std::vector<Diagnostic>* warnings) {
  const ast::Domain domain = parse_domain(domain_text, domain_name);
  const ast::Problem problem = parse_problem(problem_text, problem_name);
  return build_task(domain, problem, options, warnings);
}

LiftedTask load_task(const std::string& domain_file, const std::string& problem_file,
                     const FrontEndOptions& options, std::vector<Diagnostic>* warnings) {
  const std::string domain_text = read_text_file(domain_file);
  const std::string problem_text = read_text_file(problem_file);
  return build_task(domain_text, domain_file, problem_text, problem_file, options, warnings);
}

}  // namespace fleetplan::planner::pddl
