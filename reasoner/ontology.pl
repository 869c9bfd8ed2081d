:- module(ontology,
          [ load_ontology/1,            % +File
            load_scene/1,               % +File
            scene_loaded/1,             % -SceneName
            individual/2,               % ?Name, ?IRI
            individual_of/2,            % ?Name, +ClassLocalName
            members_of_class/2,         % +ClassLocalName, -Names
            value/3,                    % +Name, +PropertyLocalName, -Value
            related/3,                  % ?Name, +PropertyLocalName, ?OtherName
            inferred_from_k/5           % +Question, +Of, ?Template, :Goal, -Answers
          ]).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(semweb/rdfs)).
:- use_module(library(sgml)).

/** <module> Access to the abstract knowledge K

Loads the manipulation TBox and one scene ABox at a time, and gives the other
modules access to the scene's individuals by their local names (the names the
scene file and the planner use, e.g. `car`), so no IRI leaves the reasoner.
*/

:- rdf_register_prefix(manip, 'https://w3id.org/ontological_planner/manipulation#').

manip_iri(Local, IRI) :-
    atom_concat('https://w3id.org/ontological_planner/manipulation#', Local, IRI).

:- dynamic scene_graph/2.      % scene_graph(Graph, Namespace)
:- dynamic class_members/2.    % class_members(Class, Names): memo of individual_of/2, sorted Names
:- dynamic class_member/2.     % class_member(Class, Name): the same memo, one fact per member
:- dynamic class_memoized/1.   % class_memoized(Class): both memos hold Class
:- dynamic value_memo/3.       % value_memo(Name, Property, some(Value) or none): memo of value/3
:- dynamic related_memo/3.     % related_memo(Name, Property, Others): memo of related/3
:- dynamic k_memo/3.           % k_memo(Question, Of, Answers): memo of inferred_from_k/5

%   K changes only when an OWL file is loaded, so what is read from it is
%   remembered until the next load_ontology/1 or load_scene/1. Only what K
%   names is remembered (individuals of the scene, classes and properties of
%   the TBox), so queries about arbitrary names cannot grow the memos.
forget_memos :-
    retractall(class_members(_, _)),
    retractall(class_member(_, _)),
    retractall(class_memoized(_)),
    retractall(value_memo(_, _, _)),
    retractall(related_memo(_, _, _)),
    retractall(k_memo(_, _, _)).

%!  load_ontology(+File) is det.
%
%   Loads an OWL (RDF/XML) file into its own graph, replacing an earlier
%   version of that graph.
%
%   @error existence_error(source_sink, File) if File does not exist.
%   @error syntax_error(owl(File, Message)) if File is not valid RDF/XML.

load_ontology(File) :-
    must_be(atom, File),
    (   exists_file(File)
    ->  true
    ;   existence_error(source_sink, File)
    ),
    absolute_file_name(File, Abs),
    catch(load_structure(Abs, _, [dialect(xmlns), max_errors(0)]),
          XmlError, owl_syntax_error(Abs, XmlError)),
    forget_memos,
    catch(rdf_load(Abs, [graph(Abs), format(xml), silent(true)]),
          E, owl_syntax_error(Abs, E)),
    (   rdf_graph(Abs)
    ->  true
    ;   throw(error(syntax_error(owl(Abs, 'no triples')), _))
    ).

owl_syntax_error(File, error(Formal, _)) :-
    !,
    format(string(Msg), "~q", [Formal]),
    throw(error(syntax_error(owl(File, Msg)), _)).
owl_syntax_error(File, E) :-
    format(string(Msg), "~q", [E]),
    throw(error(syntax_error(owl(File, Msg)), _)).

%!  load_scene(+File) is det.
%
%   Loads a scene ABox, unloading the previously loaded scene. The scene's
%   namespace is its owl:Ontology IRI followed by `#`.
%
%   @error existence_error(source_sink, File)
%   @error domain_error(scene_ontology, File) if File declares no owl:Ontology.

load_scene(File) :-
    load_ontology(File),
    absolute_file_name(File, Graph),
    (   rdf(Ontology, rdf:type, owl:'Ontology', Graph)
    ->  true
    ;   rdf_unload_graph(Graph),
        domain_error(scene_ontology, File)
    ),
    atom_concat(Ontology, '#', Namespace),
    forall(( scene_graph(Old, _), Old \== Graph ), rdf_unload_graph(Old)),
    retractall(scene_graph(_, _)),
    forget_memos,
    assertz(scene_graph(Graph, Namespace)).

%!  scene_loaded(-SceneName) is semidet.
%
%   SceneName is the file base name of the loaded scene ABox.

scene_loaded(Name) :-
    scene_graph(Graph, _),
    file_base_name(Graph, Base),
    file_name_extension(Name, _, Base).

%!  individual(?Name, ?IRI) is nondet.
%
%   Name is the local name of IRI, an individual of the loaded scene.

individual(Name, IRI) :-
    scene_graph(Graph, Namespace),
    (   ( atom(Name) ; atom(IRI) )
    ->  atom_concat(Namespace, Name, IRI),
        once(rdf(IRI, rdf:type, _, Graph))
    ;   rdf_resource_of_graph(IRI, Graph),
        atom_concat(Namespace, Name, IRI)
    ).

rdf_resource_of_graph(IRI, Graph) :-
    findall(S, rdf(S, rdf:type, _, Graph), Ss),
    sort(Ss, Sorted),
    member(IRI, Sorted).

%!  individual_of(?Name, +Class) is nondet.
%
%   Name is a scene individual that is an instance of the manip class with
%   local name Class, directly or through rdfs:subClassOf.

individual_of(Name, Class) :-
    must_be(atom, Class),
    (   atom(Name), class_memoized(Class)
    ->  class_member(Class, Name)           % indexed: no copy of the member list per test
    ;   members_of_class(Class, Names),
        (   atom(Name)
        ->  memberchk(Name, Names)
        ;   member(Name, Names)
        )
    ).

%!  members_of_class(+Class, -Names) is det.
%
%   The scene individuals of Class (local names, an ordered set). They are
%   computed once per loaded K (load_ontology/1 and load_scene/1 forget
%   them), as answering them walks the whole scene.
members_of_class(Class, Names) :-
    (   class_members(Class, Cached)
    ->  Names = Cached
    ;   manip_iri(Class, ClassIRI),
        findall(N, ( individual(N, IRI), rdfs_individual_of(IRI, ClassIRI) ), Found),
        sort(Found, Names),
        (   known_resource(ClassIRI)
        ->  assertz(class_members(Class, Names)),
            forall(member(N, Names), assertz(class_member(Class, N))),
            assertz(class_memoized(Class))
        ;   true
        )
    ).

%!  inferred_from_k(+Question, +Of, ?Template, :Goal, -Answers) is det.
%
%   Answers is findall(Template, Goal) for a Goal that K alone answers (no
%   world fact): question Question (an atom) of Of (an atom, e.g. the
%   object asked about), asked once per loaded K. A Goal that raises an
%   error keeps nothing: it is asked again the next time (an error may be
%   the query's time limit, not K's).

:- meta_predicate inferred_from_k(+, +, ?, 0, -).

inferred_from_k(Question, Of, Template, Goal, Answers) :-
    (   k_memo(Question, Of, Known)
    ->  true
    ;   findall(Template, Goal, Known),
        with_mutex(ontology_memo, ( k_memo(Question, Of, _) -> true ; assertz(k_memo(Question, Of, Known)) ))
    ),
    Answers = Known.

known_resource(IRI) :-
    once(( rdf(IRI, _, _) ; rdf(_, _, IRI) )).

known_property(Property) :-
    manip_iri(Property, P),
    once(( rdf(P, _, _) ; rdf(_, P, _) )).

%!  value(+Name, +Property, -Value) is semidet.
%
%   Value is the number or atom of data property manip:Property of the
%   individual Name.

value(Name, Property, Value) :-
    atom(Name),
    atom(Property),
    !,
    (   value_memo(Name, Property, Known)
    ->  true
    ;   (   value_in_graph(Name, Property, V)
        ->  Known = some(V)
        ;   Known = none
        ),
        (   individual(Name, _), known_property(Property)
        ->  assertz(value_memo(Name, Property, Known))
        ;   true
        )
    ),
    Known = some(Value).
value(Name, Property, Value) :-
    value_in_graph(Name, Property, Value).

value_in_graph(Name, Property, Value) :-
    individual(Name, IRI),
    manip_iri(Property, P),
    rdf(IRI, P, Literal),
    literal_value(Literal, Value),
    !.

literal_value(literal(type(_, Lexical)), Value) :-
    !,
    atom_number_or_atom(Lexical, Value).
literal_value(literal(lang(_, Lexical)), Lexical) :- !.
literal_value(literal(Lexical), Value) :-
    atom_number_or_atom(Lexical, Value).

atom_number_or_atom(Lexical, Value) :-
    (   atom_number(Lexical, Number)
    ->  Value = Number
    ;   Value = Lexical
    ).

%!  related(?Name, +Property, ?Other) is nondet.
%
%   Scene individuals Name and Other are linked by object property
%   manip:Property.

related(Name, Property, Other) :-
    atom(Name),
    atom(Property),
    !,
    (   related_memo(Name, Property, Known)
    ->  true
    ;   findall(O, related_in_graph(Name, Property, O), Known),
        (   individual(Name, _), known_property(Property)
        ->  assertz(related_memo(Name, Property, Known))
        ;   true
        )
    ),
    (   atom(Other)
    ->  memberchk(Other, Known)
    ;   member(Other, Known)
    ).
related(Name, Property, Other) :-
    related_in_graph(Name, Property, Other).

related_in_graph(Name, Property, Other) :-
    manip_iri(Property, P),
    individual(Name, IRI),
    rdf(IRI, P, OtherIRI),
    individual(Other, OtherIRI).
