// The default domain as PDDL text, parsed by the library's own reader (so the text that is written
// out for external planners is exactly the one the built-in planner uses).
#include "task/default_domain.hpp"

#include "task/pddl_parser.hpp"

namespace srp::task {

const std::string& default_domain_pddl() {
  static const std::string text = R"PDDL(; libsrp pick-and-place domain: scene-graph relations on / in / ontable / near (virtual regions).
(define (domain srp-tabletop)
  (:requirements :strips :typing)
  (:types item virtual level - object)
  (:predicates
    (ontable ?x - item)
    (on ?x - item ?y - item)
    (in ?x - object ?y - object)
    (clear ?x - item)
    (holding ?x - item)
    (handempty)
    (has ?p - item ?v - virtual)
    (region-for ?v - virtual ?x - item)
    (loose ?x - item)
    (load ?c - item ?n - level)
    (anchors ?p - item ?n - level)
    (succ ?n - level ?m - level)
    (zero ?n - level)
    (can-on ?y - item)
    (can-in ?y - item))

  ; ---- picks: from the table / from a convex supporter / out of a container, x in no region
  (:action pick-from-table
    :parameters (?x - item ?z - level)
    :precondition (and (handempty) (clear ?x) (ontable ?x) (loose ?x) (zero ?z) (load ?x ?z) (anchors ?x ?z))
    :effect (and (holding ?x) (not (ontable ?x)) (not (handempty)) (not (clear ?x))))
  (:action pick-from-on
    :parameters (?x - item ?y - item ?z - level)
    :precondition (and (handempty) (clear ?x) (on ?x ?y) (loose ?x) (zero ?z) (load ?x ?z) (anchors ?x ?z))
    :effect (and (holding ?x) (clear ?y) (not (on ?x ?y)) (not (handempty)) (not (clear ?x))))
  (:action pick-from-in
    :parameters (?x - item ?c - item ?z - level ?m - level ?n - level)
    :precondition (and (handempty) (clear ?x) (in ?x ?c) (loose ?x) (zero ?z) (load ?x ?z) (anchors ?x ?z)
                       (load ?c ?m) (succ ?n ?m))
    :effect (and (holding ?x) (load ?c ?n) (not (load ?c ?m)) (not (in ?x ?c)) (not (handempty)) (not (clear ?x))))

  ; ---- the same picks when x lies in region ?v of parent ?p: x leaves the region
  (:action pick-from-table-near
    :parameters (?x - item ?z - level ?v - virtual ?p - item ?a - level ?b - level)
    :precondition (and (handempty) (clear ?x) (ontable ?x) (zero ?z) (load ?x ?z) (anchors ?x ?z)
                       (in ?v ?x) (has ?p ?v) (anchors ?p ?a) (succ ?b ?a))
    :effect (and (holding ?x) (loose ?x) (anchors ?p ?b) (not (anchors ?p ?a)) (not (in ?v ?x))
                 (not (ontable ?x)) (not (handempty)) (not (clear ?x))))
  (:action pick-from-on-near
    :parameters (?x - item ?y - item ?z - level ?v - virtual ?p - item ?a - level ?b - level)
    :precondition (and (handempty) (clear ?x) (on ?x ?y) (zero ?z) (load ?x ?z) (anchors ?x ?z)
                       (in ?v ?x) (has ?p ?v) (anchors ?p ?a) (succ ?b ?a))
    :effect (and (holding ?x) (clear ?y) (loose ?x) (anchors ?p ?b) (not (anchors ?p ?a)) (not (in ?v ?x))
                 (not (on ?x ?y)) (not (handempty)) (not (clear ?x))))
  (:action pick-from-in-near
    :parameters (?x - item ?c - item ?z - level ?m - level ?n - level ?v - virtual ?p - item ?a - level ?b - level)
    :precondition (and (handempty) (clear ?x) (in ?x ?c) (zero ?z) (load ?x ?z) (anchors ?x ?z)
                       (load ?c ?m) (succ ?n ?m) (in ?v ?x) (has ?p ?v) (anchors ?p ?a) (succ ?b ?a))
    :effect (and (holding ?x) (load ?c ?n) (loose ?x) (anchors ?p ?b) (not (anchors ?p ?a)) (not (in ?v ?x))
                 (not (load ?c ?m)) (not (in ?x ?c)) (not (handempty)) (not (clear ?x))))

  ; ---- places: on the table / on a convex item / into a container (not held: it is clear)
  (:action place-on-table
    :parameters (?x - item)
    :precondition (holding ?x)
    :effect (and (ontable ?x) (clear ?x) (handempty) (not (holding ?x))))
  (:action place-on
    :parameters (?x - item ?y - item)
    :precondition (and (holding ?x) (can-on ?y) (clear ?y))
    :effect (and (on ?x ?y) (clear ?x) (handempty) (not (clear ?y)) (not (holding ?x))))
  (:action place-in
    :parameters (?x - item ?c - item ?m - level ?n - level)
    :precondition (and (holding ?x) (can-in ?c) (clear ?c) (load ?c ?m) (succ ?m ?n))
    :effect (and (in ?x ?c) (load ?c ?n) (clear ?x) (handempty) (not (load ?c ?m)) (not (holding ?x))))

  ; ---- the same places, also inside region ?v of parent ?p (the paper's "near")
  (:action place-near-on-table
    :parameters (?x - item ?v - virtual ?p - item ?a - level ?b - level)
    :precondition (and (holding ?x) (region-for ?v ?x) (has ?p ?v) (anchors ?p ?a) (succ ?a ?b))
    :effect (and (ontable ?x) (in ?v ?x) (anchors ?p ?b) (clear ?x) (handempty)
                 (not (anchors ?p ?a)) (not (loose ?x)) (not (holding ?x))))
  (:action place-near-on
    :parameters (?x - item ?y - item ?v - virtual ?p - item ?a - level ?b - level)
    :precondition (and (holding ?x) (can-on ?y) (clear ?y) (region-for ?v ?x) (has ?p ?v) (anchors ?p ?a) (succ ?a ?b))
    :effect (and (on ?x ?y) (in ?v ?x) (anchors ?p ?b) (clear ?x) (handempty)
                 (not (clear ?y)) (not (anchors ?p ?a)) (not (loose ?x)) (not (holding ?x))))
  (:action place-near-in
    :parameters (?x - item ?c - item ?m - level ?n - level ?v - virtual ?p - item ?a - level ?b - level)
    :precondition (and (holding ?x) (can-in ?c) (clear ?c) (load ?c ?m) (succ ?m ?n)
                       (region-for ?v ?x) (has ?p ?v) (anchors ?p ?a) (succ ?a ?b))
    :effect (and (in ?x ?c) (load ?c ?n) (in ?v ?x) (anchors ?p ?b) (clear ?x) (handempty)
                 (not (load ?c ?m)) (not (anchors ?p ?a)) (not (loose ?x)) (not (holding ?x))))
)
)PDDL";
  return text;
}

const Domain& default_domain() {
  static const Domain domain = parse_domain(default_domain_pddl(), "srp-tabletop (built-in domain)");
  return domain;
}

}  // namespace srp::task
