// Shared helpers of the temporal tests: tasks from inline text or from the repository's files.
#pragma once

#include <string>

#include "planner/pddl/front_end.h"
#include "planner/temporal/temporal_task.h"

namespace fleetplan::planner::temporal::testing {

inline LiftedTemporalTask lifted_from_text(const std::string& domain, const std::string& problem) {
  return build_temporal_task(pddl::parse_domain(domain, "domain.pddl"),
                             pddl::parse_problem(problem, "problem.pddl"));
}

inline std::string repo_file(const std::string& relative) {
  return std::string(FLEETPLAN_SOURCE_DIR) + "/" + relative;
}

// A tiny domain with an at-end condition, a timed initial literal window and a duration
// inequality.
inline const char* kTinyDomain = R"(
(define (domain tiny)
  (:requirements :strips :durative-actions :timed-initial-literals :duration-inequalities)
  (:predicates (open) (done) (ready) (rested))
  (:durative-action work :parameters ()
    :duration (= ?duration 5)
    :condition (and (at start (ready)) (at end (open)))
    :effect (at end (done)))
  (:durative-action rest :parameters ()
    :duration (and (>= ?duration 1) (<= ?duration 3))
    :condition (at start (ready))
    :effect (at end (rested))))
)";
inline const char* kTinyProblem = R"(
(define (problem tiny-1) (:domain tiny)
  (:init (ready) (at 10 (open)) (at 20 (not (open))))
  (:goal (and (done) (rested)))
  (:metric minimize (total-time)))
)";

}  // namespace fleetplan::planner::temporal::testing
