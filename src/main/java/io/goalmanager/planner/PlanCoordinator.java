package io.goalmanager.planner;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Unifier;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.ReentrantLock;

/**
 * The plans being carried out on one Goal Manager's real state, and the rule that orders
 * conflicting ones (avoiding and resolving conflicts between actions, as DIARC's Goal Manager does with a planner; {@code docs/planning.md}):
 *
 * <p>Two plans conflict when they need the same lock, or when a step of one deletes a fact the
 * other's remaining steps or goal need (or makes true a fact they need false). A goal whose plan
 * conflicts with plans already running is planned again from the state those plans will leave
 * (their remaining steps applied to the current facts), with their goals added to its own, and
 * waits until they have ended before its first step. Plans are made one at a time
 * ({@link #planning()}), so that two goals planning together still see each other. Simulated goals
 * do not take part: each has its own state. Thread-safe.
 */
final class PlanCoordinator {
    /** A plan being carried out (or waiting to be) for one goal. */
    static final class Active {
        final long goalId;
        final long seq;
        final List<Predicate> goal;
        private volatile List<PlanStep> steps;
        private volatile int next;
        private volatile boolean ended;

        Active(long goalId, long seq, List<Predicate> goal, List<PlanStep> steps) {
            this.goalId = goalId;
            this.seq = seq;
            this.goal = List.copyOf(goal);
            this.steps = List.copyOf(steps);
        }

        /** The steps not yet run. */
        List<PlanStep> remaining() {
            List<PlanStep> s = steps;
            int n = Math.min(next, s.size());
            return s.subList(n, s.size());
        }

        boolean ended() {
            return ended;
        }
    }

    private final ReentrantLock planning = new ReentrantLock();
    private final List<Active> active = new CopyOnWriteArrayList<>();
    private final AtomicLong seqs = new AtomicLong();

    /** Held while a goal plans for the real state and registers its plan. */
    ReentrantLock planning() {
        return planning;
    }

    /** Registers a plan (or, for {@code existing}, replaces its steps after a replan). */
    Active register(Active existing, long goalId, List<Predicate> goal, List<PlanStep> steps) {
        if (existing != null) {
            existing.steps = List.copyOf(steps);
            existing.next = 0;
            return existing;
        }
        Active a = new Active(goalId, seqs.incrementAndGet(), goal, steps);
        active.add(a);
        return a;
    }

    /** Step {@code next} is the next to run. */
    void advance(Active a, int next) {
        a.next = next;
    }

    /** The plan has ended (done, failed or cancelled). */
    void release(Active a) {
        if (a != null) {
            a.ended = true;
            active.remove(a);
        }
    }

    /** The running plans of other goals registered before {@code mine} (all of them when mine is null). */
    List<Active> before(Active mine, long goalId) {
        List<Active> out = new ArrayList<>();
        for (Active a : active) {
            if (a.goalId != goalId && (mine == null || a.seq < mine.seq) && !a.ended) {
                out.add(a);
            }
        }
        return out;
    }

    /** What makes {@code steps} (for {@code goal}) conflict with {@code other}'s remaining plan, or null. */
    static String conflict(List<PlanStep> steps, List<Predicate> goal, Active other) {
        List<PlanStep> theirs = other.remaining();
        Set<String> locks = new HashSet<>();
        for (PlanStep s : steps) {
            locks.addAll(s.entry().getLocks());
        }
        for (PlanStep s : theirs) {
            for (String l : s.entry().getLocks()) {
                if (locks.contains(l)) {
                    return s.text() + " of goal " + other.goalId + " needs lock " + l + " too";
                }
            }
        }
        String t = threat(steps, theirs, other.goal);
        if (t != null) {
            return t + ", which goal " + other.goalId + " needs";
        }
        t = threat(theirs, steps, goal);
        return t == null ? null : "goal " + other.goalId + "'s " + t + ", which this goal needs";
    }

    /** A step of {@code by} that undoes what {@code victim}'s steps or goal need, or null. */
    private static String threat(List<PlanStep> by, List<PlanStep> victim, List<Predicate> victimGoal) {
        List<Term> needTrue = new ArrayList<>();
        List<Term> needFalse = new ArrayList<>();
        for (PlanStep s : victim) {
            split(s.pre(), needTrue, needFalse);
        }
        split(victimGoal, needTrue, needFalse);
        for (PlanStep s : by) {
            for (Predicate d : s.del()) {
                for (Term n : needTrue) {
                    if (Unifier.unify(d.untyped(), n) != null) {
                        return s.text() + " deletes " + n;
                    }
                }
            }
            for (Predicate a : s.add()) {
                for (Term n : needFalse) {
                    if (Unifier.unify(a.untyped(), n) != null) {
                        return s.text() + " makes " + n + " true";
                    }
                }
            }
        }
        return null;
    }

    private static void split(List<Predicate> literals, List<Term> pos, List<Term> neg) {
        for (Predicate l : literals) {
            (l.isNegation() ? neg : pos).add(Facts.atom(l).untyped());
        }
    }

    /** The facts after the remaining steps of {@code plans}, in order. */
    static Set<Term> project(Set<Term> facts, List<Active> plans) {
        Set<Term> s = facts;
        for (Active a : plans) {
            s = Facts.apply(s, a.remaining());
        }
        return s;
    }
}
