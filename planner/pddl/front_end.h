// The PDDL front end: text -> AST -> checked LiftedTask.
//
//   parse_domain / parse_problem   X3 grammar (grammar_def.h), SyntaxError with position
//   build_task                     semantic pass per section (build_*.cc), SemanticError or
//                                  UnsupportedFeature with position, warnings
//   load_task                      the same from files, FileError when one cannot be read
//
// Everything downstream (normaliser, grounder, validator) starts from load_task or build_task;
// the temporal planner starts from the AST (build_temporal_task, planner/temporal/temporal_task.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "planner/errors.h"
#include "planner/lifted_task.h"
#include "planner/pddl/ast.h"

namespace fleetplan::planner::pddl {

struct FrontEndOptions {
  bool strict = false;  // strict: every warning is an error
};

// Reads both files (FileError if missing / a directory / unreadable), parses (SyntaxError),
// checks (SemanticError), builds the task (UnsupportedFeature for constructs we cannot plan
// with). Warnings are appended to *warnings (if not null) unless strict, then they throw
// SemanticError.
LiftedTask load_task(const std::string& domain_file, const std::string& problem_file,
                     const FrontEndOptions& options, std::vector<Diagnostic>* warnings);

// The same from text; the names are used in messages.
LiftedTask build_task(std::string_view domain_text, const std::string& domain_name,
                      std::string_view problem_text, const std::string& problem_name,
                      const FrontEndOptions& options, std::vector<Diagnostic>* warnings);

// The same from parsed files.
LiftedTask build_task(const ast::Domain& domain, const ast::Problem& problem,
                      const FrontEndOptions& options, std::vector<Diagnostic>* warnings);

// The parser alone (tests, and the temporal planner, which builds its task from the AST). Both
// throw SyntaxError. Files are read with planner::read_text_file (errors.h).
ast::Domain parse_domain(std::string_view text, const std::string& file_name);
ast::Problem parse_problem(std::string_view text, const std::string& file_name);

}  // namespace fleetplan::planner::pddl
