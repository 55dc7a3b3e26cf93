/**
 * A kit for testing scripts and components with JUnit 5 (see {@code docs/testing.md}).
 *
 * <ul>
 *   <li>{@link io.goalmanager.testing.TestGoalManager}: a Goal Manager built for one test from
 *       scripts, Prolog and components, whose goals are run and waited for (bounded) in one call;</li>
 *   <li>{@link io.goalmanager.testing.GoalManagerExtension}: a JUnit extension that builds one for
 *       each test and closes it afterwards;</li>
 *   <li>{@link io.goalmanager.testing.GoalAssertions}: assertions on a goal's outcome whose failure
 *       messages show its context tree and {@code op:log} lines;</li>
 *   <li>{@link io.goalmanager.testing.AslTests}: test actions written in ASL, one dynamic test each.</li>
 * </ul>
 *
 * <p>JUnit ({@code org.junit.jupiter:junit-jupiter-api}) is an optional dependency of the
 * library: it is needed by the extension and the ASL tests only, and a test project has it anyway.
 */
package io.goalmanager.testing;
