:- module(reasoner_user, []).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(semweb/rdfs)).
:- use_module(manipulation).
:- use_module(task).
:- use_module(ontology, [individual/2, individual_of/2, value/3, related/3, scene_loaded/1]).
:- use_module(world_state, [world_body/5, world_goal/2, world_physics/2, world_bounds/4]).

/** <module> The module client queries run in

Generic queries from the query server are run here, after query_guard has
checked them against its allow-list. It sees the manipulation predicates,
read-only access to the ontology and the world facts, SWI-Prolog's built-ins
and RDF queries; it exports nothing and holds no state of the reasoner.
*/
