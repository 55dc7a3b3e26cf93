package io.goalmanager.bench;

import jason.architecture.AgArch;
import jason.asSemantics.Agent;
import jason.asSemantics.Circumstance;
import jason.asSemantics.Intention;
import jason.asSemantics.TransitionSystem;
import jason.asSyntax.Literal;
import jason.util.Config;

import java.io.StringReader;
import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * The Jason 3.2.1 baseline of {@code bin/bench goals}: Jason's many-goals scenario, one agent given
 * {@code n} achievement goals {@code !tick(gI)} at once, each handled by the plan below (a context
 * check, one arithmetic step, one belief addition, the same work as our small goal), reasoning
 * cycles run back to back on the calling thread until every intention has ended. Run in the same
 * JVM as our figure, so both see the same machine and load.
 */
final class JasonBaseline extends AgArch {
    private static final String PLANS = String.join("\n",
            "ready(self).",
            "+!tick(N) : ready(A) <- X = 1 + 1; +ticked(N).");

    private final TransitionSystem ts;

    private JasonBaseline() throws Exception {
        Logger.getLogger("").setLevel(Level.WARNING); // Jason logs each agent's start at INFO
        // without this each agent registers with a web "mind inspector" (an HTTP server, history kept)
        Config.get().setProperty(Config.START_WEB_MI, "false");
        Agent ag = new Agent();
        ts = new TransitionSystem(ag, null, null, this);
        ag.initAg();
        ag.parseAS(new StringReader(PLANS), "bench-goals.asl");
        ag.addInitialBelsInBB();
    }

    @Override
    public String getAgName() {
        return "self";
    }

    @Override
    public boolean isRunning() {
        return true;
    }

    /**
     * Goals per second for {@code n} goals given to a fresh agent, checked afterwards: all at once
     * ({@code window} = n), or at most {@code window} at a time (more as earlier ones end). Jason
     * drops an ended intention by a linear search of the running ones, so with 10,000 at once most
     * of its time goes there (measured: 80% of its samples in {@code Intention.equals}); the
     * windowed run is its best case. Returns goals/s and the bytes allocated from the first goal
     * given to the last intention's end, then the seconds and bytes that parsing the n goals from
     * text took beforehand ({@code Literal.parseLiteral}, outside the timed window), and the
     * process's CPU nanoseconds in the timed window, then the CPU nanoseconds of its threads in the
     * window by kind ({@link TaskCpu#KINDS}: Jason's reasoning is the calling thread's, "submitter").
     */
    static double[] measure(int n, int window) throws Exception {
        JasonBaseline a = new JasonBaseline();
        // the goals are parsed before the clock starts (Jason's best case); what parsing them costs
        // is measured apart, for the comparison with ours from text, which parses in its window
        String[] texts = new String[n];
        for (int i = 0; i < n; i++) {
            texts[i] = "tick(g" + i + ")";
        }
        Literal[] goals = new Literal[n];
        long p0 = Allocation.total();
        long pt0 = System.nanoTime();
        for (int i = 0; i < n; i++) {
            goals[i] = Literal.parseLiteral(texts[i]);
        }
        double parseSeconds = (System.nanoTime() - pt0) / 1e9;
        long parseBytes = Allocation.total() - p0;
        Circumstance c = a.ts.getC();
        long a0 = Allocation.total();
        long c0 = Allocation.processCpuNanos();
        TaskCpu tasks = TaskCpu.start();
        long t0 = System.nanoTime();
        int given = 0;
        jason.bb.BeliefBase bb = a.ts.getAg().getBB();
        int initial = bb.size();
        while (given < n || c.hasEvent() || c.hasRunningIntention()) {
            // goals in flight: given minus ticked (the belief base counts its beliefs in a field);
            // Circumstance.getNbRunningIntentions walks a queue, which took a quarter of Jason's
            // samples here when asked every cycle: the harness's cost, not Jason's
            int room = window - (given - (bb.size() - initial));
            for (; room > 0 && given < n; room--) {
                c.addAchvGoal(goals[given++], Intention.EmptyInt);
            }
            a.ts.reasoningCycle();
        }
        long t = System.nanoTime() - t0;
        long cpu = Allocation.processCpuNanos() - c0;
        long[] split = tasks.since();
        long bytes = Allocation.total() - a0;
        int ticked = a.ts.getAg().getBB().size() - 1;
        if (ticked != n) {
            throw new IllegalStateException("Jason baseline: " + ticked + " of " + n + " goals ticked");
        }
        double[] out = new double[5 + split.length];
        double[] head = {n / (t / 1e9), bytes, parseSeconds, parseBytes, cpu};
        System.arraycopy(head, 0, out, 0, head.length);
        for (int i = 0; i < split.length; i++) {
            out[5 + i] = split[i];
        }
        return out;
    }
}
