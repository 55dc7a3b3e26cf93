package io.goalmanager.planner;

import org.apache.logging.log4j.LogManager;
import org.apache.logging.log4j.Logger;

import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * Makes the planner of a Goal Manager. PDDL4J is an optional dependency of the library: when it is
 * not on the class path, {@link #pddl4j()} gives a planner whose every plan fails with
 * {@link #PDDL4J_MISSING}, so that a goal that needs a plan fails with that explanation instead of
 * a {@code NoClassDefFoundError} (and goals that need no plan run as usual).
 */
public final class Planners {
    /** Why planning fails when PDDL4J is missing. */
    public static final String PDDL4J_MISSING = "planning needs PDDL4J on the class path: add the dependency "
            + "com.github.pellierd:pddl4j:3.8.3 (see docs/embedding.md, optional features), or plan nothing "
            + "(planner none)";

    /** A class of PDDL4J that {@link Pddl4jPlanner} uses. */
    static final String PDDL4J_PROBE = "fr.uga.pddl4j.planners.statespace.hsp.HSP";

    private Planners() {
    }

    /** The PDDL4J planner, or a planner that explains that PDDL4J is missing. */
    public static Planner pddl4j() {
        return pddl4jPresent(Planners.class.getClassLoader()) ? new Pddl4jPlanner() : new Unavailable(PDDL4J_MISSING);
    }

    /** True when PDDL4J can be loaded by {@code loader}. */
    static boolean pddl4jPresent(ClassLoader loader) {
        try {
            Class.forName(PDDL4J_PROBE, false, loader);
            return true;
        } catch (ClassNotFoundException | LinkageError e) {
            return false;
        }
    }

    /** A planner that cannot plan: every plan FAILED with the same message, logged once. */
    static final class Unavailable implements Planner {
        private static final Logger LOG = LogManager.getLogger(Planners.class);
        private final String message;
        private final AtomicBoolean warned = new AtomicBoolean();

        Unavailable(String message) {
            this.message = message;
        }

        @Override
        public Plan plan(PlanningProblem problem) {
            if (warned.compareAndSet(false, true)) {
                LOG.warn(message);
            }
            return new Plan(Plan.Outcome.FAILED, List.of(), List.of(), "", "", Set.of(), 0, message);
        }
    }
}
