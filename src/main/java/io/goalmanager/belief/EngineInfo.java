package io.goalmanager.belief;

import java.util.List;
import java.util.Set;

/**
 * What one of a belief's Prolog engines holds (diagnostics, and the proof in tests that nothing
 * else got in): its libraries, the primitives a goal can reach, the withheld builtins that only
 * raise a permission error, its arithmetic functors and its directives (none once built).
 *
 * @param libraries  the tuProlog libraries loaded, by class name
 * @param primitives the builtins written in Java that goals can call, as {@code name/arity}
 * @param refused    the withheld builtins, each of which raises {@code permission_error}
 * @param functors   the evaluable functors of arithmetic
 * @param directives the directive primitives (empty: the belief consults no theory through tuProlog)
 */
public record EngineInfo(List<String> libraries, Set<String> primitives, Set<String> refused,
        Set<String> functors, Set<String> directives) {
}
