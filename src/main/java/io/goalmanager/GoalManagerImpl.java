package io.goalmanager;

import io.goalmanager.action.ActionConstraints;
import io.goalmanager.action.ActionStatus;
import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.belief.PrologBelief;
import io.goalmanager.belief.PrologLimits;
import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.ComponentScanner;
import io.goalmanager.db.DatabaseListener;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.execution.ExecutionEnvironment;
import io.goalmanager.execution.GoalThreads;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.Predicate;
import io.goalmanager.goal.BasicGoalManager;
import io.goalmanager.goal.BuiltinActions;
import io.goalmanager.goal.ExecutionType;
import io.goalmanager.goal.Goal;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalListener;
import io.goalmanager.goal.GoalResolver;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.operators.StandardOperators;
import io.goalmanager.planner.PlannerSettings;
import io.goalmanager.planner.Planners;
import io.goalmanager.planner.PlanningGoalSolver;
import io.goalmanager.remote.RemoteConfig;
import io.goalmanager.remote.RemoteServer;
import io.goalmanager.selector.ActionSelector;
import io.goalmanager.selector.UtilitarianActionSelector;
import io.goalmanager.state.StateMachine;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The Goal Manager component: sets up the Action Database (scripts and primitives), the state
 * machine and the BasicGoalManager, and offers the public API.
 */
public final class GoalManagerImpl implements GoalManager {
    private static final Logger LOG = LogManager.getLogger(GoalManagerImpl.class);

    private final String agentName;
    private final ActionDatabase db = new ActionDatabase();
    private final OperatorDatabase ops = StandardOperators.database();
    private final StateMachine state;
    private final ActionConstraints constraints = new ActionConstraints();
    private final ExecutionEnvironment env;
    private final BasicGoalManager goals;
    private final AslLoader loader;
    private final ScriptLibrary scripts;
    private final PlannerSettings plannerSettings;
    private volatile RemoteServer remote;
    private volatile boolean closed;

    private GoalManagerImpl(Builder b) {
        this.agentName = b.agentName;
        this.state = new StateMachine(new PrologBelief(b.beliefLimits));
        ClassLoader cl = b.classLoader != null ? b.classLoader : Thread.currentThread().getContextClassLoader();
        if (cl == null) {
            cl = GoalManagerImpl.class.getClassLoader();
        }
        this.loader = new AslLoader(cl, ops::has);
        this.scripts = new ScriptLibrary(loader, db);
        for (String a : b.badActions) {
            constraints.forbidAction(a);
        }
        for (Predicate p : b.badStates) {
            constraints.forbidState(p);
        }
        this.env = new ExecutionEnvironment("gm-" + agentName, db, ops, state, constraints, agentName, cl, b.maxDepth,
                b.goalThreads, b.goalThreadKind);
        env.setRecordBindings(b.recordBindings);
        ActionSelector selector = b.selector != null ? b.selector : new UtilitarianActionSelector();
        GoalResolver resolver = new GoalResolver(db, constraints, selector);
        this.goals = new BasicGoalManager(env, resolver);
        this.plannerSettings = b.planner;
        if (b.planner.kind() == PlannerSettings.Kind.PDDL4J) {
            resolver.setPlanner(new PlanningGoalSolver(b.planner, Planners.pddl4j(), db, constraints, goals::getGoal));
        }
        goals.setRetention(b.goalRetention);
        goals.setSimulatedStateRetention(b.simulatedStateRetention);
        registerComponent(new BuiltinActions(goals));
        db.addListener(new DatabaseListener() {
            @Override
            public void entryAdded(ActionEntry entry) {
            }

            @Override
            public void entryRemoved(ActionEntry entry) {
                env.forget(entry);
            }
        });
    }

    /** A builder; {@code build()} loads everything given. */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * A Goal Manager set up from command-line style arguments ({@code -agentname}, {@code -dbfile},
     * {@code -beliefinit}, {@code -component}, {@code -badaction}, {@code -badstate}, {@code -selector},
     * {@code -goal}, ...). The {@code -goal}s are submitted.
     */
    public static GoalManagerImpl fromArgs(String... args) {
        Options o = Options.parse(args);
        GoalManagerImpl gm = o.toBuilder().build();
        for (String g : o.goals()) {
            gm.submitGoal(g);
        }
        return gm;
    }

    // ------------------------------------------------------------------ scripts and components

    /**
     * Loads a script file, or every {@code .asl} file under a folder. A file with an error loads
     * nothing; its entries (if loaded before) stay as they were. Returns one result per file.
     */
    public List<LoadResult> loadScripts(Path path) {
        return scripts.loadScripts(path);
    }

    /** Loads script text (from the API or the editor) under the name {@code source}. */
    public LoadResult loadScriptText(String text, String source) {
        return scripts.loadScriptText(text, source);
    }

    /** Every load result so far (files that failed included). */
    public List<LoadResult> getLoadResults() {
        return scripts.getLoadResults();
    }

    /** The script files and folders given to load ({@code -dbfile}). */
    public List<Path> getScriptRoots() {
        return scripts.getScriptRoots();
    }

    /** The loader this Goal Manager uses (its class loader and operator checks). */
    public AslLoader getLoader() {
        return loader;
    }

    @Override
    public void registerComponent(Object component, String... groups) {
        String agent = null;
        for (String g : groups) {
            if (g.startsWith("agent:")) {
                agent = g.substring("agent:".length());
            }
        }
        ComponentScanner.Scan scan = ComponentScanner.scan(component, agent);
        for (String w : scan.warnings()) {
            LOG.warn(w);
        }
        for (PrimitiveEntry e : scan.entries()) {
            db.add(e);
        }
    }

    @Override
    public void unregisterComponent(Object component) {
        for (ActionEntry e : db.getEntries()) {
            if (e instanceof PrimitiveEntry && ((PrimitiveEntry) e).getComponent() == component) {
                db.remove(e);
            }
        }
    }

    /**
     * Where components in other processes attach ({@code -grpcport}, {@link Builder#grpc}), or null
     * when this Goal Manager serves none. See {@code docs/remote.md}.
     */
    public RemoteServer getRemoteServer() {
        return remote;
    }

    // ------------------------------------------------------------------ goals

    @Override
    public long submitGoal(String goal) {
        return submitGoal(goal, ExecutionType.ACT);
    }

    @Override
    public long submitGoal(Predicate goal) {
        return submitGoal(goal, ExecutionType.ACT);
    }

    @Override
    public long submitGoal(String goal, ExecutionType type) {
        return submitGoal(Fol.parsePredicate(goal), type);
    }

    @Override
    public long submitGoal(Predicate goal, ExecutionType type) {
        return goals.submit(goal, type);
    }

    /**
     * Submits a goal as {@link #submitGoal(Predicate, ExecutionType)} does, for a caller that submits
     * goals in bursts from a loop of its own: the wake-up of the goal thread that will run it may be
     * handed to {@code wakeUp}, which must run it soon (at the end of the loop's pass), and one
     * wake-up serves every goal given before it runs. The HTTP service's selector submits so: one goal
     * thread woken per pass over its ready connections, not one per goal. On virtual goal threads
     * this is {@code submitGoal(goal, type)}.
     */
    public long submitGoal(Predicate goal, ExecutionType type, java.util.concurrent.Executor wakeUp) {
        return goals.submit(goal, type, java.util.Objects.requireNonNull(wakeUp, "wakeUp"));
    }

    @Override
    public GoalStatus getGoalStatus(long goalId) {
        return goals.getGoalStatus(goalId);
    }

    @Override
    public ActionStatus getActionStatus(long goalId) {
        return goals.getActionStatus(goalId);
    }

    @Override
    public GoalStatus joinOnGoal(long goalId, long timeoutMillis) {
        return goals.join(goalId, timeoutMillis);
    }

    @Override
    public boolean cancelGoal(long goalId) {
        return goals.cancel(goalId);
    }

    @Override
    public boolean suspendGoal(long goalId) {
        return goals.suspend(goalId);
    }

    @Override
    public boolean resumeGoal(long goalId) {
        return goals.resume(goalId);
    }

    @Override
    public List<GoalInfo> getGoals() {
        return goals.getGoals();
    }

    /** The goal itself (context tree, simulated state), or null for an unknown id. */
    public Goal getGoal(long goalId) {
        return goals.getGoal(goalId);
    }

    @Override
    public StateMachine getStateMachine() {
        return state;
    }

    @Override
    public ActionDatabase getActionDatabase() {
        return db;
    }

    public OperatorDatabase getOperatorDatabase() {
        return ops;
    }

    public ActionConstraints getConstraints() {
        return constraints;
    }

    public ExecutionEnvironment getEnvironment() {
        return env;
    }

    public BasicGoalManager getBasicGoalManager() {
        return goals;
    }

    public String getAgentName() {
        return agentName;
    }

    /** How this Goal Manager plans ({@code -planner} and the flags with it). */
    public PlannerSettings getPlannerSettings() {
        return plannerSettings;
    }

    @Override
    public void addGoalListener(GoalListener listener) {
        goals.addListener(listener);
    }

    public void removeGoalListener(GoalListener listener) {
        goals.removeListener(listener);
    }

    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        goals.close(); // cancels the goals: their remote calls are told to stop
        RemoteServer r = remote;
        if (r != null) {
            r.close();
        }
        env.close();
        state.close();
    }

    // ------------------------------------------------------------------ builder

    /** Sets up a Goal Manager. */
    public static final class Builder {
        private String agentName = "self";
        private final List<Path> dbFiles = new ArrayList<>();
        private final List<Path> beliefFiles = new ArrayList<>();
        private final List<Object[]> components = new ArrayList<>();
        private final List<String> badActions = new ArrayList<>();
        private final List<Predicate> badStates = new ArrayList<>();
        private ActionSelector selector;
        private ClassLoader classLoader;
        private int maxDepth = ExecutionEnvironment.DEFAULT_MAX_DEPTH;
        /** 0: the default of the threads' kind. */
        private int goalThreads;
        private GoalThreads.Kind goalThreadKind;
        private boolean failOnScriptErrors = true;
        private boolean recordBindings;
        private int goalRetention = BasicGoalManager.DEFAULT_RETENTION;
        private int simulatedStateRetention = BasicGoalManager.DEFAULT_SIMULATED_STATE_RETENTION;
        private PlannerSettings planner = PlannerSettings.defaults();
        private RemoteConfig remote;
        private PrologLimits beliefLimits = PrologLimits.DEFAULT;

        private Builder() {
        }

        /**
         * Serves remote components on this port of 127.0.0.1 (0: any free port); see
         * {@link #grpc(RemoteConfig)} for the other settings.
         */
        public Builder grpcPort(int port) {
            this.remote = RemoteConfig.builder().port(port).build();
            return this;
        }

        /**
         * Serves remote components ({@code -grpcport}): components in other processes attach over
         * gRPC and their actions are primitives while they stay attached. Null serves none.
         */
        public Builder grpc(RemoteConfig config) {
            this.remote = config;
            return this;
        }

        /**
         * The bounds of the belief's Prolog queries, rule evaluations and directives (time,
         * inferences, solutions, term sizes, engines); {@link PrologLimits#DEFAULT} unless set.
         */
        public Builder beliefLimits(PrologLimits limits) {
            if (limits == null) {
                throw new IllegalArgumentException("beliefLimits is null");
            }
            this.beliefLimits = limits;
            return this;
        }

        /** The default actor ({@code -agentname}, default {@code self}). */
        public Builder agentName(String name) {
            this.agentName = name;
            return this;
        }

        /** A script file or a folder of scripts to load. */
        public Builder dbFile(Path path) {
            dbFiles.add(path);
            return this;
        }

        /** A Prolog file of facts and rules loaded into the belief at start. */
        public Builder beliefInit(Path path) {
            beliefFiles.add(path);
            return this;
        }

        /** A component whose {@code @Action} methods become primitives; groups such as {@code agent:robot1}. */
        public Builder component(Object component, String... groups) {
            components.add(new Object[] {component, groups});
            return this;
        }

        public Builder badAction(String name) {
            badActions.add(name);
            return this;
        }

        public Builder badState(String predicate) {
            badStates.add(Fol.parsePredicate(predicate));
            return this;
        }

        public Builder selector(ActionSelector s) {
            this.selector = s;
            return this;
        }

        /** Class loader for script types, operators' classes and {@code -component}s. */
        public Builder classLoader(ClassLoader cl) {
            this.classLoader = cl;
            return this;
        }

        /** Limit of nested action calls (default 1000). */
        public Builder maxDepth(int depth) {
            this.maxDepth = depth;
            return this;
        }

        /**
         * The most threads goals and async blocks run on at once (default 20,000 platform threads, or
         * 1,000,000 virtual threads, see {@link #goalThreadKind}): running, blocked
         * and compute-bound ones together. Beyond it, new goals stay {@code PENDING} until a thread is
         * free. See {@code docs/goals.md}, "Goals that compute".
         */
        public Builder goalThreads(int max) {
            if (max < 1) {
                throw new IllegalArgumentException("goalThreads must be at least 1: " + max);
            }
            this.goalThreads = max;
            return this;
        }

        /**
         * Which threads goals, async blocks and primitives run on: {@code VIRTUAL} (JDK 21 and newer),
         * {@code PLATFORM} (a pool, any JDK) or {@code AUTO} (virtual when the JDK has them). Without
         * this, the system property {@code goalmanager.goalThreads} decides ({@code auto} by
         * default: virtual threads on JDK 21 and newer, platform threads on JDK 17). See {@code docs/goals.md}, "Goal threads".
         */
        public Builder goalThreadKind(GoalThreads.Kind kind) {
            this.goalThreadKind = kind;
            return this;
        }

        /**
         * How many ended goals are remembered (default 100,000; older ones are forgotten).
         *
         * @throws IllegalArgumentException when {@code n} is less than 1
         */
        public Builder goalRetention(int n) {
            if (n < 1) {
                throw new IllegalArgumentException("goalRetention must be at least 1: " + n
                        + " (the last ended goal is always remembered)");
            }
            this.goalRetention = n;
            return this;
        }

        /**
         * How many ended SIMULATE goals keep their simulated state (default 1,000; 0: none). Older
         * ones stay listed with their status, times and context tree, but release the copy:
         * {@link io.goalmanager.goal.Goal#getState()} answers null and
         * {@link io.goalmanager.goal.Goal#isStateReleased()} true. See {@code docs/goals.md}, "Simulation".
         *
         * @throws IllegalArgumentException when {@code n} is negative
         */
        public Builder simulatedStateRetention(int n) {
            this.simulatedStateRetention = BasicGoalManager.checkSimulatedStateRetention(n);
            return this;
        }

        /**
         * How to plan for goals no single permissible action reaches (default: PDDL4J, 2 s per
         * plan, 3 replans); {@link PlannerSettings#none()} plans nothing. See {@code docs/planning.md}.
         */
        public Builder planner(PlannerSettings settings) {
            this.planner = java.util.Objects.requireNonNull(settings, "settings");
            return this;
        }

        /** The planner by name: {@code none} or {@code pddl4j}, with the other settings as they are. */
        public Builder planner(String kind) {
            this.planner = planner.withKind(PlannerSettings.Kind.parse(kind));
            return this;
        }

        /**
         * Whether every action's context record keeps its bound variables when the action ends
         * ({@link io.goalmanager.execution.ContextRecord#getBindings()}), for tests and tools that
         * show them (default false: it costs a print of each value per action).
         */
        public Builder recordBindings(boolean on) {
            this.recordBindings = on;
            return this;
        }

        /** Whether {@link #build()} throws when a script does not load (default true). */
        public Builder failOnScriptErrors(boolean fail) {
            this.failOnScriptErrors = fail;
            return this;
        }

        /**
         * Builds and loads everything.
         *
         * @throws ScriptLoadException when a script has errors (and {@link #failOnScriptErrors} is on)
         */
        public GoalManagerImpl build() {
            GoalManagerImpl gm = new GoalManagerImpl(this);
            try {
                for (Path p : beliefFiles) {
                    gm.state.loadProlog(p);
                }
                for (Object[] c : components) {
                    gm.registerComponent(c[0], (String[]) c[1]);
                }
                List<LoadResult> failed = new ArrayList<>();
                for (Path p : dbFiles) {
                    for (LoadResult r : gm.loadScripts(p)) {
                        if (!r.ok()) {
                            failed.add(r);
                        }
                    }
                }
                if (!failed.isEmpty() && failOnScriptErrors) {
                    throw new ScriptLoadException(failed);
                }
                if (remote != null) {
                    // last: components that attach find the scripts and local components in place
                    gm.remote = RemoteServer.start(gm.db, gm.agentName, remote, "gm-" + gm.agentName);
                }
            } catch (RuntimeException e) {
                gm.close();
                throw e;
            }
            return gm;
        }
    }
}
