package io.goalmanager.testsupport;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import java.util.stream.Collectors;

/**
 * A Goal Manager built for one test from script text (or test resources), facts and components,
 * with every {@code op:log} line captured. Always used in try-with-resources:
 *
 * <pre>{@code
 * try (ScriptRun run = ScriptRun.with().resource("asl/execution/control.asl").fact("at(a)").start()) {
 *     ScriptRun.Outcome o = run.goal("ifTest()");
 *     assertThat(o.status()).isEqualTo(GoalStatus.SUCCEEDED);
 *     assertThat(run.messages()).containsExactly(...);
 * }
 * }</pre>
 */
public final class ScriptRun implements AutoCloseable {
    /** How long {@link #goal(String)} waits for a goal before the test fails. */
    public static final long DEFAULT_TIMEOUT_MS = 10_000;

    /** One captured {@code op:log} call. */
    public record LogLine(long goalId, String level, String message) {
        @Override
        public String toString() {
            return level + " " + message;
        }
    }

    /** How a goal ended (or where it was when the join gave up). */
    public record Outcome(long id, GoalStatus status, ActionStatus actionStatus, String failCondition,
                          List<String> messages) {
        public boolean succeeded() {
            return status == GoalStatus.SUCCEEDED;
        }

        @Override
        public String toString() {
            return "goal " + id + " " + status + " " + actionStatus + (failCondition == null ? "" : " " + failCondition)
                    + " logs=" + messages;
        }
    }

    private final GoalManagerImpl gm;
    private final List<LogLine> lines = new CopyOnWriteArrayList<>();

    private ScriptRun(GoalManagerImpl gm) {
        this.gm = gm;
    }

    public static Builder with() {
        return new Builder();
    }

    /** A run of one script text. */
    public static ScriptRun of(String scriptText) {
        return with().script(scriptText).start();
    }

    /** The Goal Manager under test. */
    public GoalManagerImpl gm() {
        return gm;
    }

    public long submit(String goal) {
        return gm.submitGoal(goal);
    }

    public long submit(String goal, ExecutionType type) {
        return gm.submitGoal(goal, type);
    }

    /** Runs {@code goal} and asserts it SUCCEEDED with action status SUCCESS; the outcome for more checks. */
    public Outcome succeeded(String goal) {
        Outcome o = goal(goal);
        org.assertj.core.api.Assertions.assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.SUCCEEDED);
        org.assertj.core.api.Assertions.assertThat(o.actionStatus()).as(o.toString()).isEqualTo(ActionStatus.SUCCESS);
        return o;
    }

    /** Runs {@code goal} and asserts it FAILED with this action status; the outcome for more checks. */
    public Outcome failed(String goal, ActionStatus status) {
        Outcome o = goal(goal);
        org.assertj.core.api.Assertions.assertThat(o.status()).as(o.toString()).isEqualTo(GoalStatus.FAILED);
        org.assertj.core.api.Assertions.assertThat(o.actionStatus()).as(o.toString()).isEqualTo(status);
        return o;
    }

    /** Submits a goal and waits (10 s at most) for it to end. */
    public Outcome goal(String goal) {
        return join(submit(goal), DEFAULT_TIMEOUT_MS);
    }

    public Outcome simulate(String goal) {
        return join(submit(goal, ExecutionType.SIMULATE), DEFAULT_TIMEOUT_MS);
    }

    public Outcome join(long id) {
        return join(id, DEFAULT_TIMEOUT_MS);
    }

    /** Waits for a goal; the outcome says where it is when the wait ends (terminal or not). */
    public Outcome join(long id, long timeoutMs) {
        GoalStatus s = gm.joinOnGoal(id, timeoutMs);
        GoalInfo info = info(id);
        return new Outcome(id, s, gm.getActionStatus(id), info == null ? null : info.failCondition(), messages(id));
    }

    public GoalInfo info(long id) {
        for (GoalInfo g : gm.getGoals()) {
            if (g.id() == id) {
                return g;
            }
        }
        return null;
    }

    /** Every captured line, {@code LEVEL message}, in the order logged. */
    public List<String> logs() {
        return lines.stream().map(LogLine::toString).collect(Collectors.toList());
    }

    /** Every captured message (without level), in the order logged. */
    public List<String> messages() {
        return lines.stream().map(LogLine::message).collect(Collectors.toList());
    }

    /** The messages one goal logged (async blocks included). */
    public List<String> messages(long goalId) {
        return lines.stream().filter(l -> l.goalId() == goalId).map(LogLine::message).collect(Collectors.toList());
    }

    public List<LogLine> lines() {
        return new ArrayList<>(lines);
    }

    /** Waits until some message equals {@code message}; false when {@code timeoutMs} passed first. */
    public boolean awaitMessage(String message, long timeoutMs) {
        long deadline = System.currentTimeMillis() + timeoutMs;
        while (System.currentTimeMillis() < deadline) {
            if (messages().contains(message)) {
                return true;
            }
            sleep(5);
        }
        return messages().contains(message);
    }

    /** Waits until the goal has {@code status}; false when {@code timeoutMs} passed first. */
    public boolean awaitStatus(long id, GoalStatus status, long timeoutMs) {
        long deadline = System.currentTimeMillis() + timeoutMs;
        while (System.currentTimeMillis() < deadline) {
            if (gm.getGoalStatus(id) == status) {
                return true;
            }
            sleep(5);
        }
        return gm.getGoalStatus(id) == status;
    }

    /**
     * Waits until a listener's record of one goal holds a terminal status: {@code joinOnGoal} may
     * return a moment before the listeners have been told.
     */
    public static void awaitTerminalEvent(List<GoalStatus> events, long timeoutMs) {
        long deadline = System.currentTimeMillis() + timeoutMs;
        while (events.stream().noneMatch(GoalStatus::isTerminated) && System.currentTimeMillis() < deadline) {
            sleep(2);
        }
    }

    /** Waits until {@code condition} holds; false when {@code timeoutMs} passed first. */
    public static boolean await(java.util.function.BooleanSupplier condition, long timeoutMs) {
        long deadline = System.currentTimeMillis() + timeoutMs;
        while (!condition.getAsBoolean()) {
            if (System.currentTimeMillis() >= deadline) {
                return false;
            }
            sleep(2);
        }
        return true;
    }

    public boolean holds(String query) {
        return gm.getStateMachine().holds(query);
    }

    public static void sleep(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }

    @Override
    public void close() {
        gm.close();
    }

    /** Reads a test resource as text. */
    public static String resourceText(String name) {
        try (InputStream in = ScriptRun.class.getClassLoader().getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalArgumentException("no test resource " + name);
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Sets up a run. */
    public static final class Builder {
        private final List<String[]> scripts = new ArrayList<>();
        private final List<String> facts = new ArrayList<>();
        private final List<String> prolog = new ArrayList<>();
        private final List<Object[]> components = new ArrayList<>();
        private final List<Consumer<GoalManagerImpl.Builder>> config = new ArrayList<>();

        private Builder() {
        }

        /** Script text (must load without errors). */
        public Builder script(String text) {
            scripts.add(new String[] {"script" + scripts.size() + ".asl", text});
            return this;
        }

        /** A script from the test resources, e.g. {@code asl/execution/control.asl}. */
        public Builder resource(String name) {
            scripts.add(new String[] {name, resourceText(name)});
            return this;
        }

        /** A fact asserted into the belief before anything runs. */
        public Builder fact(String... fact) {
            facts.addAll(List.of(fact));
            return this;
        }

        /** Prolog clauses (facts and rules, each ending in a dot) loaded before anything runs. */
        public Builder prolog(String clauses) {
            prolog.add(clauses);
            return this;
        }

        public Builder component(Object component, String... groups) {
            components.add(new Object[] {component, groups});
            return this;
        }

        /** Anything else the Goal Manager's builder offers (agentName, badAction, selector, maxDepth...). */
        public Builder configure(Consumer<GoalManagerImpl.Builder> c) {
            config.add(c);
            return this;
        }

        public ScriptRun start() {
            GoalManagerImpl.Builder b = GoalManagerImpl.builder();
            for (Consumer<GoalManagerImpl.Builder> c : config) {
                c.accept(b);
            }
            for (Object[] c : components) {
                b.component(c[0], (String[]) c[1]);
            }
            GoalManagerImpl gm = b.build();
            ScriptRun run = new ScriptRun(gm);
            try {
                gm.getEnvironment().addLogListener((id, level, msg) -> run.lines.add(new LogLine(id, level, msg)));
                for (String p : prolog) {
                    Path f = Files.createTempFile("scriptrun", ".pl");
                    try {
                        Files.writeString(f, p);
                        gm.getStateMachine().loadProlog(f);
                    } finally {
                        Files.deleteIfExists(f);
                    }
                }
                for (String f : facts) {
                    gm.getStateMachine().assertFact(f);
                }
                for (String[] s : scripts) {
                    LoadResult r = gm.loadScriptText(s[1], s[0]);
                    if (!r.ok()) {
                        throw new IllegalArgumentException("script " + s[0] + " does not load: " + r.errors());
                    }
                }
            } catch (IOException e) {
                gm.close();
                throw new UncheckedIOException(e);
            } catch (RuntimeException e) {
                gm.close();
                throw e;
            }
            return run;
        }
    }
}
