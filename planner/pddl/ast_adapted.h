// Boost.Fusion adaptation of the AST, so that X3 can fill the structs member by member.
#pragma once

#include <boost/fusion/include/adapt_struct.hpp>

#include "planner/pddl/ast.h"

BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Name, text)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Variable, text)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Number, value)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Type, keyword, names)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::TypedNames, names, type)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::TypedVariables, variables, type)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::FunctionTerm, function, terms)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::ArithmeticExpression, op, operands)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Atom, predicate, terms)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Connective, keyword, children)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Quantified, keyword, variables, body)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Comparison, op, lhs, rhs)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::TimedFormula, when, body)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::NegatedAtom, keyword, atom)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::NumericEffect, op, target, value)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::AndEffect, keyword, children)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::ForallEffect, keyword, variables, body)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::WhenEffect, keyword, condition, body)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::TimedEffect, when, body)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Requirements, keyword, names)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::TypesSection, keyword, types)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::ConstantsSection, keyword, constants)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::AtomSkeleton, name, parameters)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::PredicatesSection, keyword, predicates)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::TypedFunctions, functions, type)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::FunctionsSection, keyword, functions)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Action, name, parameters, precondition,
                          effect)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::DurativeAction, name, parameters, duration,
                          condition, effect)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Derived, head, body)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::DomainText, name, sections)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::FunctionInit, function, value)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::TimedInitialLiteral, time, literal)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::Metric, direction, expression)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::ObjectsSection, keyword, objects)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::InitSection, keyword, elements)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::GoalSection, keyword, goal)
BOOST_FUSION_ADAPT_STRUCT(fleetplan::planner::pddl::ast::ProblemText, name, domain, sections)
