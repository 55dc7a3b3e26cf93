package io.goalmanager.testing;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.ScriptLoadException;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.fol.Fol;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.state.StateMachine;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Queue;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.function.Consumer;
import java.util.function.Supplier;

/**
 * A Goal Manager made for one test: built from scripts, Prolog files and components, with every
 * {@code op:log} line and every action's bound variables recorded, and goals that are run and
 * waited for in one call. Close it when the test ends (try-with-resources, or let
 * {@link GoalManagerExtension} do it):
 *
 * <pre>{@code
 * try (TestGoalManager gm = TestGoalManager.builder()
 *         .scriptResource("asl/robot.asl")
 *         .prologResource("house.pl")
 *         .component(new Robot())
 *         .build()) {
 *     assertThat(gm.run("holding(self,mug)")).succeeded();
 * }
 * }</pre>
 *
 * <p>Every wait is bounded ({@link Builder#timeout(Duration)}, 10 s by default): a goal that does
 * not end in time is cancelled and the wait fails with an {@link AssertionError} that shows where
 * the goal was. Usable from any thread; needs no test framework.
 */
public final class TestGoalManager implements AutoCloseable {
    /** How long {@link #run(String)} waits for a goal unless the builder says otherwise. */
    public static final Duration DEFAULT_TIMEOUT = Duration.ofSeconds(10);

    /** How long a goal that timed out may take to end after it was cancelled. */
    private static final long CANCEL_WAIT_MS = 2_000;

    private final GoalManagerImpl gm;
    private final Duration timeout;
    // appended from goal threads; a queue, since a script may log in a loop
    private final Queue<LogLine> lines = new ConcurrentLinkedQueue<>();
    private final Map<Long, Long> submitted = new ConcurrentHashMap<>();
    private final Set<String> loadedSources = ConcurrentHashMap.newKeySet();
    private final ClassLoader classLoader;

    private TestGoalManager(GoalManagerImpl gm, Duration timeout, ClassLoader classLoader) {
        this.gm = gm;
        this.timeout = timeout;
        this.classLoader = classLoader;
        gm.getEnvironment().addLogListener((id, level, msg) -> lines.add(new LogLine(id, level, msg)));
    }

    /** A builder; it can build any number of Goal Managers (component suppliers are called for each). */
    public static Builder builder() {
        return new Builder();
    }

    // ------------------------------------------------------------------ goals

    /**
     * Submits {@code goal} (a state such as {@code holding(self,mug)} or an action signature such
     * as {@code pickUp(self,mug)}) and waits for it to end.
     *
     * @throws AssertionError when the goal does not end within the timeout (it is cancelled)
     */
    public GoalRun run(String goal) {
        return await(submit(goal), timeout);
    }

    /** Like {@link #run(String)}, with its own timeout. */
    public GoalRun run(String goal, Duration timeout) {
        return await(submit(goal), timeout);
    }

    /**
     * Runs {@code goal} as a simulation: on a copy of the state, which the returned run's
     * {@link GoalRun#state()} and {@link GoalRun#believes(String)} read; the real state is untouched.
     */
    public GoalRun simulate(String goal) {
        return await(submit(goal, ExecutionType.SIMULATE), timeout);
    }

    /** Submits a goal without waiting; its id. */
    public long submit(String goal) {
        return submit(goal, ExecutionType.ACT);
    }

    /** Submits a goal of the given type without waiting; its id. */
    public long submit(String goal, ExecutionType type) {
        long t0 = System.currentTimeMillis();
        long id = gm.submitGoal(Fol.parsePredicate(goal), type);
        submitted.put(id, t0);
        return id;
    }

    /** Waits for a submitted goal, within the timeout. */
    public GoalRun await(long goalId) {
        return await(goalId, timeout);
    }

    /**
     * Waits for a submitted goal to end.
     *
     * @throws AssertionError when it has not ended within {@code timeout}: the goal is then
     *                        cancelled, and the message shows where it was
     */
    public GoalRun await(long goalId, Duration timeout) {
        Goal g = requireGoal(goalId);
        GoalStatus s = gm.joinOnGoal(goalId, Math.max(1, timeout.toMillis()));
        if (s.isTerminated()) {
            return snapshot(goalId);
        }
        GoalRun stuck = snapshot(goalId);
        String where = stuck.report(); // before the cancel changes the tree
        gm.cancelGoal(goalId);
        GoalStatus after = gm.joinOnGoal(goalId, CANCEL_WAIT_MS);
        throw new AssertionError("goal " + goalId + " " + g.getPredicate() + " did not end within "
                + timeout.toMillis() + " ms (it was " + stuck.status() + "); it has been cancelled"
                + (after.isTerminated() ? "" : " but had not stopped " + CANCEL_WAIT_MS + " ms later")
                + "\n" + where);
    }

    /** How a goal stands now, without waiting. */
    public GoalRun snapshot(long goalId) {
        Goal g = requireGoal(goalId);
        long t0 = submitted.getOrDefault(goalId, System.currentTimeMillis());
        List<LogLine> mine = new ArrayList<>();
        for (LogLine l : lines) {
            if (l.goalId() == goalId) {
                mine.add(l);
            }
        }
        var info = g.info();
        return new GoalRun(goalId, g.getPredicate().toString(), info.status(), info.actionStatus(), info.failCondition(),
                g.getContextTree(), mine, g.getState(), System.currentTimeMillis() - t0);
    }

    private Goal requireGoal(long goalId) {
        Goal g = gm.getGoal(goalId);
        if (g == null) {
            throw new IllegalArgumentException("no goal " + goalId + " in this Goal Manager");
        }
        return g;
    }

    // ------------------------------------------------------------------ state, scripts, logs

    /** True when {@code query} holds in the belief now (Prolog variables allowed: {@code at(self,X)}). */
    public boolean believes(String query) {
        return gm.getStateMachine().holds(query);
    }

    /** The state machine (belief and history). */
    public StateMachine state() {
        return gm.getStateMachine();
    }

    /** The Goal Manager itself, for everything else of its API. */
    public GoalManagerImpl goalManager() {
        return gm;
    }

    /** Every {@code op:log} line so far, of every goal, in the order logged. */
    public List<LogLine> logs() {
        return List.copyOf(lines);
    }

    /** The timeout of {@link #run(String)} and {@link #await(long)}. */
    public Duration timeout() {
        return timeout;
    }

    /**
     * Loads more script text under the name {@code source}.
     *
     * @throws ScriptLoadException when it has errors (the message lists them as {@code FILE:LINE:COLUMN: message})
     */
    public void loadScript(String source, String text) {
        load(new ScriptSource(source, text, null));
    }

    /** Loads a script file, or every {@code .asl} file under a folder; errors as in {@link #loadScript(String, String)}. */
    public void loadScript(Path path) {
        loadAll(ScriptSource.fromPath(path, ".asl"));
    }

    /** Loads a script from the class path (a file, or a folder of {@code .asl} files). */
    public void loadScriptResource(String name) {
        loadAll(ScriptSource.fromResource(classLoader, name, ".asl"));
    }

    /** True when a script of this name (a file's absolute path, or the source given) was loaded. */
    boolean hasLoaded(String source) {
        return loadedSources.contains(source);
    }

    private void loadAll(List<ScriptSource> sources) {
        List<LoadResult> failed = new ArrayList<>();
        for (ScriptSource s : sources) {
            LoadResult r = loadQuietly(s);
            if (r != null && !r.ok()) {
                failed.add(r);
            }
        }
        if (!failed.isEmpty()) {
            throw new ScriptLoadException(failed);
        }
    }

    void load(ScriptSource s) {
        LoadResult r = loadQuietly(s);
        if (r != null && !r.ok()) {
            throw new ScriptLoadException(List.of(r));
        }
    }

    /** Loads unless that source was loaded before; null when it was. */
    private LoadResult loadQuietly(ScriptSource s) {
        if (!loadedSources.add(s.name())) {
            return null;
        }
        return gm.loadScriptText(s.text(), s.name());
    }

    private void loadProlog(ScriptSource s) {
        gm.getStateMachine().getBelief().loadTheory(s.text(), s.name());
    }

    /** Cancels every goal and stops every thread of the Goal Manager (bounded: a few seconds at most). */
    @Override
    public void close() {
        gm.close();
    }

    // ------------------------------------------------------------------ builder

    /**
     * What a test's Goal Manager is made of. Scripts, Prolog and facts are loaded in the order
     * given, after the components are registered: Prolog and facts first, then scripts.
     */
    public static final class Builder {
        private String agentName = "self";
        private Duration timeout = DEFAULT_TIMEOUT;
        private ClassLoader classLoader;
        private final List<Consumer<TestGoalManager>> scripts = new ArrayList<>();
        private final List<Consumer<TestGoalManager>> beliefs = new ArrayList<>();
        private final List<Object[]> components = new ArrayList<>();
        private final List<Consumer<GoalManagerImpl.Builder>> config = new ArrayList<>();
        private int prologTexts;

        private Builder() {
        }

        /** The default actor of goals and scripts ({@code self} unless set). */
        public Builder agentName(String name) {
            this.agentName = Objects.requireNonNull(name, "name");
            return this;
        }

        /** The name of the default actor. */
        public String agentName() {
            return agentName;
        }

        /** A script file, or a folder whose {@code .asl} files are all loaded. */
        public Builder script(Path path) {
            Objects.requireNonNull(path, "path");
            scripts.add(t -> t.loadScript(path));
            return this;
        }

        /** A script on the class path ({@code asl/robot.asl}, or a folder such as {@code asl}). */
        public Builder scriptResource(String name) {
            Objects.requireNonNull(name, "name");
            scripts.add(t -> t.loadScriptResource(name));
            return this;
        }

        /** Script text; {@code source} names it in load messages. */
        public Builder scriptText(String source, String text) {
            Objects.requireNonNull(text, "text");
            scripts.add(t -> t.loadScript(source, text));
            return this;
        }

        /** A Prolog file (facts and rules) for the belief. */
        public Builder prolog(Path file) {
            Objects.requireNonNull(file, "file");
            beliefs.add(t -> ScriptSource.fromPath(file, ".pl").forEach(t::loadProlog));
            return this;
        }

        /** A Prolog file on the class path ({@code house.pl}), or a folder of {@code .pl} files. */
        public Builder prologResource(String name) {
            Objects.requireNonNull(name, "name");
            beliefs.add(t -> ScriptSource.fromResource(t.classLoader, name, ".pl").forEach(t::loadProlog));
            return this;
        }

        /** Prolog clauses, each ending in a dot: {@code "on(table,mug). reachable(self,X) :- room(X)."}. */
        public Builder prologText(String clauses) {
            Objects.requireNonNull(clauses, "clauses");
            String name = "prologText" + (++prologTexts);
            beliefs.add(t -> t.loadProlog(new ScriptSource(name, clauses, null)));
            return this;
        }

        /** Ground facts asserted into the belief: {@code fact("on(table,mug)", "at(self,kitchen)")}. */
        public Builder fact(String... facts) {
            List<String> copy = List.of(facts);
            beliefs.add(t -> copy.forEach(f -> t.state().assertFact(f)));
            return this;
        }

        /**
         * A component whose {@code @Action} methods become primitives. The same instance serves
         * every Goal Manager this builder makes: for a fresh one per test, pass a supplier.
         *
         * @param groups such as {@code agent:robot1}, to make the actions that agent's
         */
        public Builder component(Object component, String... groups) {
            Objects.requireNonNull(component, "component");
            components.add(new Object[] {(Supplier<Object>) () -> component, groups});
            return this;
        }

        /** A component made anew for each Goal Manager: {@code component(Robot::new)}. */
        public Builder component(Supplier<?> factory, String... groups) {
            Objects.requireNonNull(factory, "factory");
            components.add(new Object[] {factory, groups});
            return this;
        }

        /** How long {@link TestGoalManager#run(String)} waits for a goal (default 10 s). */
        public Builder timeout(Duration timeout) {
            if (timeout.isNegative() || timeout.isZero()) {
                throw new IllegalArgumentException("the timeout must be positive: " + timeout);
            }
            this.timeout = timeout;
            return this;
        }

        /** The class loader for class path resources, script types and components (default: the thread's). */
        public Builder classLoader(ClassLoader loader) {
            this.classLoader = loader;
            return this;
        }

        /** Anything else of the Goal Manager's own builder: {@code configure(b -> b.badAction("jump"))}. */
        public Builder configure(Consumer<GoalManagerImpl.Builder> c) {
            config.add(Objects.requireNonNull(c, "c"));
            return this;
        }

        /**
         * Builds a Goal Manager and loads everything given.
         *
         * @throws ScriptLoadException      when a script does not load ({@code FILE:LINE:COLUMN: message} each)
         * @throws IllegalArgumentException for a missing file or resource
         */
        public TestGoalManager build() {
            ClassLoader cl = classLoader != null ? classLoader : Thread.currentThread().getContextClassLoader();
            if (cl == null) {
                cl = TestGoalManager.class.getClassLoader();
            }
            GoalManagerImpl.Builder b = GoalManagerImpl.builder().agentName(agentName).classLoader(cl).recordBindings(true);
            for (Consumer<GoalManagerImpl.Builder> c : config) {
                c.accept(b);
            }
            for (Object[] c : components) {
                Object component = ((Supplier<?>) c[0]).get();
                if (component == null) {
                    throw new IllegalArgumentException("a component supplier gave null");
                }
                b.component(component, (String[]) c[1]);
            }
            TestGoalManager t = new TestGoalManager(b.build(), timeout, cl);
            try {
                for (Consumer<TestGoalManager> s : beliefs) {
                    s.accept(t);
                }
                for (Consumer<TestGoalManager> s : scripts) {
                    s.accept(t);
                }
            } catch (RuntimeException | Error e) {
                t.close();
                throw e;
            }
            return t;
        }
    }
}
