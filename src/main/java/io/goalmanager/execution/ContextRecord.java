package io.goalmanager.execution;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.fol.Term;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * One node of a goal's context tree: the goal itself, an action call (with its bound arguments),
 * an async block, an observation or a plan (whose steps are its children), with its status, times
 * and fail condition. The editor's goal viewer and the
 * service show it live. A node keeps at most {@link #MAX_CHILDREN} children (the newest), so that
 * loops of calls do not grow without bound.
 */
public final class ContextRecord {
    /** Children kept per node; older ones are dropped and counted. */
    public static final int MAX_CHILDREN = 200;

    /** What the node stands for. */
    public enum Kind { GOAL, ACTION, ASYNC, OBSERVATION, PLAN }

    private final Kind kind;
    private volatile Object text;
    private final long started = System.currentTimeMillis();
    private volatile long ended;
    private volatile ActionStatus status = ActionStatus.INITIALIZED;
    private volatile Term failCondition;
    private volatile Map<String, String> bindings = Map.of();
    /** Null until the first child (most action nodes of small goals have none); guarded by this node. */
    private List<ContextRecord> children;
    private int dropped;

    public ContextRecord(Kind kind, String text) {
        this.kind = kind;
        this.text = text;
    }

    /** A record whose text is made from {@code text.toString()} when first asked for. */
    ContextRecord(Kind kind, Object text) {
        this.kind = kind;
        this.text = text;
    }

    ContextRecord child(Kind kind, Object text) {
        ContextRecord c = new ContextRecord(kind, text);
        synchronized (this) {
            if (children == null) {
                children = new ArrayList<>(2);
            } else if (children.size() >= MAX_CHILDREN) {
                children.remove(0);
                dropped++;
            }
            children.add(c);
        }
        return c;
    }

    /** Forgets every child (counted as dropped): what they refer to (call arguments) can be collected. */
    void dropChildren() {
        synchronized (this) {
            if (children != null) {
                dropped += children.size();
                children.clear();
            }
        }
    }

    void setStatus(ActionStatus s) {
        status = s;
    }

    void setBindings(Map<String, String> b) {
        bindings = b;
    }

    void end(ActionStatus s, Term condition) {
        failCondition = condition;
        status = s;
        ended = System.currentTimeMillis();
    }

    public Kind getKind() {
        return kind;
    }

    /** The call as made, with its arguments bound: {@code walk(self,kitchen)}. */
    public String getText() {
        Object t = text;
        if (!(t instanceof String)) {
            t = String.valueOf(t);
            text = t;
        }
        return (String) t;
    }

    public ActionStatus getStatus() {
        return status;
    }

    public Term getFailCondition() {
        return failCondition;
    }

    /**
     * The action's variables with a value when it ended ({@code ?to=kitchen}, {@code !start=hall}),
     * in name order, {@code ?actor} left out; empty unless the Goal Manager records them
     * ({@code GoalManagerImpl.Builder.recordBindings}, on in the test kit) and for other kinds of node.
     */
    public Map<String, String> getBindings() {
        return bindings;
    }

    /** Epoch milliseconds. */
    public long getStarted() {
        return started;
    }

    /** Epoch milliseconds, 0 while running. */
    public long getEnded() {
        return ended;
    }

    /** A snapshot of the children, oldest first. */
    public List<ContextRecord> getChildren() {
        synchronized (this) {
            return children == null ? new ArrayList<>(0) : new ArrayList<>(children);
        }
    }

    /** Children dropped because the node had too many. */
    public int getDroppedChildren() {
        synchronized (this) {
            return dropped;
        }
    }

    @Override
    public String toString() {
        return getText() + " " + status + (failCondition == null ? "" : " " + failCondition);
    }
}
