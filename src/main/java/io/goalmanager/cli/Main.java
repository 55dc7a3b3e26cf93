package io.goalmanager.cli;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.ScriptLoadException;
import io.goalmanager.asl.AslLoader;
import io.goalmanager.asl.AslProblem;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ScriptChecker;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.belief.BeliefException;
import io.goalmanager.db.OperatorDatabase;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Predicate;
import io.goalmanager.goal.GoalInfo;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.service.AgentService;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

/** {@code bin/goal-manager}: the command line of {@code docs/semantics.md#cli} and {@code docs/service.md}. */
public final class Main {
    private Main() {
    }

    public static void main(String[] args) {
        int code = run(args, System.out, System.err);
        System.out.flush();
        System.exit(code);
    }

    /** Runs the command line; returns the exit code (0 success, 1 a goal did not succeed, 2 bad usage or scripts). */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        Options o;
        try {
            o = Options.parse(args);
        } catch (Options.UsageException e) {
            err.println("goal-manager: " + e.getMessage());
            err.println("goal-manager: -help lists every flag");
            return 2;
        }
        if (o.helpRequested()) {
            out.print(Options.usage());
            return 0;
        }
        if (o.versionRequested()) {
            out.println("goal-manager " + version());
            return 0;
        }
        if (o.check) {
            return check(o, out);
        }
        List<Predicate> goals = new ArrayList<>();
        for (String g : o.goals()) {
            try {
                goals.add(Fol.parsePredicate(g));
            } catch (FolParseException e) {
                err.println("goal-manager: -goal " + g + ": " + e.getMessage());
                return 2;
            }
        }
        warnIgnored(o, err);
        GoalManagerImpl gm;
        try {
            // the editor opens on scripts with errors, so that they can be fixed there
            gm = o.toBuilder().failOnScriptErrors(!o.editor || o.once).build();
        } catch (Options.UsageException e) {
            err.println("goal-manager: " + e.getMessage());
            return 2;
        } catch (ScriptLoadException e) {
            for (AslProblem p : e.getErrors()) {
                err.println(p);
            }
            return 2;
        } catch (UncheckedIOException | BeliefException | IllegalArgumentException | UnsupportedOperationException e) {
            err.println("goal-manager: " + e.getMessage());
            return 2;
        }
        RemoteLauncher.announce(gm, o, err);
        for (LoadResult r : gm.getLoadResults()) {
            for (AslProblem p : r.problems()) {
                err.println(p); // errors only when -editor let the start go on
            }
        }
        if (o.belief) {
            // -belief: every change of the belief is logged (logger "belief", stderr by default)
            org.apache.logging.log4j.Logger beliefLog = org.apache.logging.log4j.LogManager.getLogger("belief");
            gm.getStateMachine().addListener(c -> beliefLog.info("{}", c));
        }
        int code = 2;
        AgentService server = null;
        SignalShutdown signals = new SignalShutdown(err);
        if (o.once) {
            // a signal cancels the goals; the report then ends with their final status
            signals.onSignal(() -> GoalShutdown.cancelAll(gm, GOAL_STOP_MILLIS, err, "signal received"));
        }
        try {
            server = ServiceLauncher.start(gm, o, err);
            List<Long> ids = new ArrayList<>();
            for (Predicate g : goals) {
                ids.add(gm.submitGoal(g));
            }
            if (o.once) {
                code = report(gm, ids, out);
            } else {
                code = serve(gm, o, server, signals, err);
            }
            return code;
        } catch (IOException e) {
            err.println("goal-manager: " + e.getMessage());
            return code;
        } finally {
            if (server != null) {
                server.close();
            }
            gm.close();
            out.flush();
            err.flush();
            signals.done(code);
            signals.close();
        }
    }

    /** Flags that mean nothing in one process, or without -port: said once, not silently dropped. */
    private static void warnIgnored(Options o, PrintStream err) {
        if (o.beliefComponent != null) {
            err.println("goal-manager: -beliefcomponent " + o.beliefComponent + ": the belief is embedded in this"
                    + " process and always used by the main state machine; the name is ignored");
        }
        if (o.port == null) {
            for (String f : o.serviceFlagsGiven()) {
                err.println("goal-manager: " + f + " has no effect without -port");
            }
        }
    }

    /** -once: one GOAL line per initial goal, in id order, as each ends. */
    static int report(GoalManagerImpl gm, List<Long> ids, PrintStream out) {
        boolean allSucceeded = true;
        for (long id : ids) {
            GoalStatus s;
            do {
                s = gm.joinOnGoal(id, 60_000);
            } while (!s.isTerminated());
            GoalInfo info = gm.getBasicGoalManager().getGoal(id).info();
            StringBuilder line = new StringBuilder("GOAL ").append(id).append(' ').append(info.status())
                    .append(' ').append(info.actionStatus()).append(' ').append(info.goal());
            if (info.failCondition() != null) {
                line.append(' ').append(info.failCondition());
            }
            out.println(line);
            out.flush();
            allSucceeded &= info.status() == GoalStatus.SUCCEEDED;
        }
        return allSucceeded ? 0 : 1;
    }

    /**
     * Without -once: runs until SIGTERM/SIGINT (or the editor closes), serving HTTP with -port. Then
     * stops in order: no new requests, every unfinished goal cancelled (their finally blocks and
     * onInterrupt hooks run) with a bounded wait, the outcome logged; exit code 0.
     */
    static int serve(GoalManagerImpl gm, Options o, AgentService server, SignalShutdown signals, PrintStream err) {
        try {
            if (o.editor && !ServiceLauncher.openEditor(gm, o, signals.stopLatch())) {
                return 2;
            }
            signals.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        if (server != null) {
            server.stopAccepting();
        }
        String why = signals.signalled() ? "signal received" : "stop requested";
        GoalShutdown.cancelAll(gm, GOAL_STOP_MILLIS, err, server == null ? why : why + "; the HTTP API takes no new requests");
        return 0;
    }

    /** Bounded wait for goals to end when stopping. */
    static final long GOAL_STOP_MILLIS = 5_000;

    /** -check: every problem of every -dbfile script; exit 2 on an error. */
    static int check(Options o, PrintStream out) {
        AslLoader loader = new AslLoader(null, OperatorDatabase.standard()::has);
        List<LoadResult> results = new ArrayList<>();
        for (Path p : o.dbFiles) {
            for (Path f : scripts(p)) {
                results.add(loader.load(f));
            }
        }
        Set<String> defined = new HashSet<>();
        for (LoadResult r : results) {
            for (ActionDefinition d : r.definitions()) {
                defined.add(d.name());
            }
        }
        boolean error = false;
        for (LoadResult r : results) {
            List<AslProblem> problems = new ArrayList<>(r.problems());
            problems.addAll(ScriptChecker.undefinedActions(r, defined::contains));
            if (o.strict) {
                problems = ScriptChecker.strict(problems);
            }
            problems.sort((a, b) -> a.line() != b.line() ? Integer.compare(a.line(), b.line())
                    : Integer.compare(a.column(), b.column()));
            for (AslProblem p : problems) {
                out.println(p);
                error |= p.isError();
            }
        }
        if (results.isEmpty()) {
            out.println("goal-manager: -check needs at least one -dbfile");
            return 2;
        }
        return error ? 2 : 0;
    }

    private static List<Path> scripts(Path p) {
        if (!Files.isDirectory(p)) {
            return List.of(p);
        }
        try (Stream<Path> s = Files.walk(p)) {
            return s.filter(f -> f.toString().endsWith(".asl")).sorted().toList();
        } catch (IOException e) {
            return List.of(p);
        }
    }

    static String version() {
        String v = Main.class.getPackage().getImplementationVersion();
        return v == null ? "development" : v;
    }
}
