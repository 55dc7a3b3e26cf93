package io.goalmanager.execution;

import io.goalmanager.action.ActionConstraints;
import io.goalmanager.db.ActionDatabase;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.state.StateMachine;
import org.apache.logging.log4j.Level;
import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;
import org.apache.logging.log4j.ThreadContext;

import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.ScheduledThreadPoolExecutor;
import java.util.concurrent.SynchronousQueue;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Everything the interpreters of one Goal Manager share: the databases, the real state, the
 * constraints, the threads (goal workers, primitive calls, timers), locks and compiled scripts.
 * Two Goal Managers never share an environment.
 */
public final class ExecutionEnvironment implements AutoCloseable {
    /** Default limit of nested action calls (recursion). */
    public static final int DEFAULT_MAX_DEPTH = 1000;
    /** Default bound of goal threads (running, blocked or compute-bound goals and async blocks). */
    public static final int DEFAULT_GOAL_THREADS = 20_000;
    /** Default bound of goal threads when they are virtual threads (each costs a few KB of heap while it waits). */
    public static final int DEFAULT_VIRTUAL_GOAL_THREADS = 1_000_000;

    final ActionDatabase db;
    final OperatorDatabase ops;
    final StateMachine state;
    final ActionConstraints constraints;
    final String agentName;
    final ClassLoader classLoader;
    final Random random = new Random();
    final int maxDepth;
    final GoalThreads executor;
    final ExecutorService primitives;
    final ScheduledThreadPoolExecutor timer;
    final LockManager locks = new LockManager();
    final AtomicLong asyncIds = new AtomicLong();
    final Map<Object, CompiledAction> compiled = new ConcurrentHashMap<>();
    final List<ExecutionListener> listeners = new CopyOnWriteArrayList<>();
    private final List<ScriptLogListener> logListeners = new CopyOnWriteArrayList<>();
    private final Logger scriptLogger = LogManager.getLogger("asl");
    private volatile GoalSolver goalSolver;
    /** Whether every action's context record keeps its bound variables (off: it costs a print per value). */
    volatile boolean recordBindings;
    private volatile boolean closed;

    public ExecutionEnvironment(String name, ActionDatabase db, OperatorDatabase ops, StateMachine state,
                                ActionConstraints constraints, String agentName, ClassLoader classLoader, int maxDepth) {
        this(name, db, ops, state, constraints, agentName, classLoader, maxDepth, DEFAULT_GOAL_THREADS);
    }

    /** @param goalThreads the most goal threads at once (at least 1); beyond it, goals wait for a free thread */
    public ExecutionEnvironment(String name, ActionDatabase db, OperatorDatabase ops, StateMachine state,
                                ActionConstraints constraints, String agentName, ClassLoader classLoader, int maxDepth,
                                int goalThreads) {
        this(name, db, ops, state, constraints, agentName, classLoader, maxDepth, goalThreads, null);
    }

    /**
     * @param goalThreads the most goal threads at once (at least 1), or 0 for the kind's default
     *                    ({@link #DEFAULT_GOAL_THREADS}, {@link #DEFAULT_VIRTUAL_GOAL_THREADS})
     * @param kind        platform or virtual threads, or {@code AUTO}; null: the system property, see {@link GoalThreads.Kind#resolve}
     */
    public ExecutionEnvironment(String name, ActionDatabase db, OperatorDatabase ops, StateMachine state,
                                ActionConstraints constraints, String agentName, ClassLoader classLoader, int maxDepth,
                                int goalThreads, GoalThreads.Kind kind) {
        this.db = db;
        this.ops = ops;
        this.state = state;
        this.constraints = constraints;
        this.agentName = agentName;
        this.classLoader = classLoader;
        this.maxDepth = maxDepth;
        int cores = Runtime.getRuntime().availableProcessors();
        if (GoalThreads.Kind.resolve(kind) == GoalThreads.Kind.VIRTUAL) {
            // JDK 21+: a virtual thread per goal, async block and primitive call (docs/architecture.md, "Threads")
            this.executor = new VirtualGoalThreads(name + "-goal", goalThreads > 0 ? goalThreads : DEFAULT_VIRTUAL_GOAL_THREADS);
            this.primitives = VirtualThreadApi.perTaskExecutor(name + "-primitive-");
        } else {
            int max = goalThreads > 0 ? goalThreads : DEFAULT_GOAL_THREADS;
            this.executor = new GoalExecutor(name + "-goal", Math.min(Math.max(2, cores), max), max, 32L << 20);
            this.primitives = new ThreadPoolExecutor(0, Integer.MAX_VALUE, 30, TimeUnit.SECONDS, new SynchronousQueue<>(),
                    named(name + "-primitive"));
        }
        this.timer = new ScheduledThreadPoolExecutor(1, named(name + "-timer"));
        this.timer.setRemoveOnCancelPolicy(true);
    }

    private static ThreadFactory named(String prefix) {
        AtomicInteger n = new AtomicInteger();
        return r -> {
            Thread t = new Thread(r, prefix + "-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        };
    }

    public ActionDatabase getActionDatabase() {
        return db;
    }

    public OperatorDatabase getOperatorDatabase() {
        return ops;
    }

    /** The real state (simulated goals use a copy). */
    public StateMachine getState() {
        return state;
    }

    public ActionConstraints getConstraints() {
        return constraints;
    }

    public String getAgentName() {
        return agentName;
    }

    /** The threads goals run on. */
    public GoalThreads getExecutor() {
        return executor;
    }

    /**
     * Whether each action's {@link ContextRecord} keeps the action's bound variables when it ends
     * ({@link ContextRecord#getBindings()}); off by default.
     */
    public void setRecordBindings(boolean on) {
        recordBindings = on;
    }

    public boolean isRecordingBindings() {
        return recordBindings;
    }

    public void setGoalSolver(GoalSolver solver) {
        this.goalSolver = solver;
    }

    GoalSolver goalSolver() {
        return goalSolver;
    }

    public void addListener(ExecutionListener l) {
        listeners.add(l);
    }

    public void removeListener(ExecutionListener l) {
        listeners.remove(l);
    }

    /** The compiled form of an entry, compiled once and kept. */
    CompiledAction compiled(io.goalmanager.db.ActionEntry entry) {
        CompiledAction c = compiled.get(entry);
        if (c == null) {
            c = compiled.computeIfAbsent(entry, e -> ScriptCompiler.compile((io.goalmanager.db.ActionEntry) e, ops));
        }
        return c;
    }

    /** Forgets compiled forms of entries no longer in the database. */
    public void forget(io.goalmanager.db.ActionEntry entry) {
        compiled.remove(entry);
    }

    public void addLogListener(ScriptLogListener l) {
        logListeners.add(l);
    }

    public void removeLogListener(ScriptLogListener l) {
        logListeners.remove(l);
    }

    void scriptLog(long goalId, Level level, String message) {
        for (ScriptLogListener l : logListeners) {
            l.logged(goalId, level.name(), message);
        }
        if (goalId > 0 && !String.valueOf(goalId).equals(ThreadContext.get("goal"))) {
            ThreadContext.put("goal", String.valueOf(goalId));
        }
        scriptLogger.log(level, message);
    }

    boolean isClosed() {
        return closed;
    }

    @Override
    public void close() {
        closed = true;
        executor.close();
        primitives.shutdownNow();
        timer.shutdownNow();
        try {
            primitives.awaitTermination(2, TimeUnit.SECONDS);
            timer.awaitTermination(2, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
