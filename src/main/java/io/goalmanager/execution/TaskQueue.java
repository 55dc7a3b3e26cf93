package io.goalmanager.execution;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;

/**
 * The waiting tasks of a {@link GoalExecutor}: a linked FIFO queue (Michael and Scott's, as
 * {@code ConcurrentLinkedQueue}) whose two ends lie on cache lines of their own, each with its
 * side's count. The submitting threads write only the tail's line (the tail and the offers), the
 * workers only the head's (the head and the takes), so a goal handed over moves the lines of its
 * own node and task between the cores, not a line both sides write. In a
 * {@code ConcurrentLinkedQueue} the head and the tail share one line, and the pool's count of queued
 * tasks another that both sides changed per task: the queue's offer was 46% of
 * {@code submitGoal}'s samples.
 */
final class TaskQueue extends TaskQueueHead {
    @SuppressWarnings("unused")
    private long q0, q1, q2, q3, q4, q5, q6, q7;

    TaskQueue() {
        Node dummy = new Node(null);
        head = dummy;
        tail = dummy;
    }

    /** Appends a task (any thread). */
    void offer(Runnable task) {
        Node node = new Node(task);
        Node t = tail;
        while (true) {
            Node n = t.next;
            if (n == null) {
                if (Node.NEXT.compareAndSet(t, null, node)) {
                    // the tail may lag a node behind: the next offer moves it on
                    TAIL.compareAndSet(this, t, node);
                    OFFERS.getAndAdd(this, 1L);
                    return;
                }
                t = tail;
            } else if (n == t) {
                // t left the queue (a taken node links to itself): start again from the head
                Node h = head;
                TAIL.compareAndSet(this, t, h);
                t = h;
            } else {
                TAIL.compareAndSet(this, t, n);
                t = n;
            }
        }
    }

    /** Takes the oldest task, or null when none waits (any thread). */
    Runnable poll() {
        while (true) {
            Node h = head;
            Node first = h.next;
            if (first == null) {
                return null;
            }
            if (first != h && HEAD.compareAndSet(this, h, first)) {
                Runnable task = first.task; // first is the new dummy: only this taker reads its task
                first.task = null;
                // the old dummy links to itself, so that an old one kept by the collector keeps no young ones alive
                Node.NEXT.setRelease(h, h);
                TAKES.getAndAdd(this, 1L);
                return task;
            }
        }
    }

    /** True when no task waits (a moment's view). */
    boolean isEmpty() {
        while (true) {
            Node h = head;
            Node first = h.next;
            if (first != h) {
                return first == null;
            }
        }
    }

    /**
     * Tasks offered and not taken yet (a moment's view: the two counts are read one after the other;
     * never below 0).
     */
    int size() {
        long taken = takes;
        long n = offers - taken;
        return n <= 0 ? 0 : (int) Math.min(Integer.MAX_VALUE, n);
    }

    /** Drops every waiting task. */
    void clear() {
        while (poll() != null) {
            // dropped
        }
    }

    /** A queued task; the node at the head is a dummy whose task was taken. */
    static final class Node {
        static final VarHandle NEXT;

        static {
            try {
                NEXT = MethodHandles.lookup().findVarHandle(Node.class, "next", Node.class);
            } catch (ReflectiveOperationException e) {
                throw new ExceptionInInitializerError(e);
            }
        }

        /** Written before the node is linked (published by the link's compare-and-set). */
        Runnable task;
        volatile Node next;

        Node(Runnable task) {
            this.task = task;
        }
    }
}

/** Padding before the tail's line. */
abstract class TaskQueuePad0 {
    @SuppressWarnings("unused")
    private long p0, p1, p2, p3, p4, p5, p6, p7;
}

/** The submitters' line: the tail and the offers counted. */
abstract class TaskQueueTail extends TaskQueuePad0 {
    static final VarHandle TAIL;
    static final VarHandle OFFERS;

    static {
        try {
            MethodHandles.Lookup l = MethodHandles.lookup();
            TAIL = l.findVarHandle(TaskQueueTail.class, "tail", TaskQueue.Node.class);
            OFFERS = l.findVarHandle(TaskQueueTail.class, "offers", long.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    volatile TaskQueue.Node tail;
    volatile long offers;
}

/** Padding between the two sides' lines. */
abstract class TaskQueuePad1 extends TaskQueueTail {
    @SuppressWarnings("unused")
    private long p10, p11, p12, p13, p14, p15, p16, p17;
}

/** The workers' line: the head and the takes counted. */
abstract class TaskQueueHead extends TaskQueuePad1 {
    static final VarHandle HEAD;
    static final VarHandle TAKES;

    static {
        try {
            MethodHandles.Lookup l = MethodHandles.lookup();
            HEAD = l.findVarHandle(TaskQueueHead.class, "head", TaskQueue.Node.class);
            TAKES = l.findVarHandle(TaskQueueHead.class, "takes", long.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    volatile TaskQueue.Node head;
    volatile long takes;
}
