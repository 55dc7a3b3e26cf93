/**
 * The nodes a script compiles to, one class per construct, grouped by kind: {@code statement}
 * (calls whose value is dropped, assignments), {@code control} (blocks, branches, loops, try,
 * exit, async and join), {@code value} (constants, variables, strings, predicate values, the
 * boolean operators) and {@code call} ({@code op: act: tsc: goal: obs:}). Their bases,
 * {@link io.goalmanager.execution.StmtNode} and {@link io.goalmanager.execution.ExprNode}, and
 * what a node may do with the running action ({@link io.goalmanager.execution.Node}) are in the
 * execution package; {@code ScriptCompiler} makes the tree. Not API.
 */
package io.goalmanager.execution.nodes;
