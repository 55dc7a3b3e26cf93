package io.goalmanager;

import io.goalmanager.belief.PrologLimits;
import io.goalmanager.planner.PlannerSettings;
import io.goalmanager.selector.ActionSelector;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The command line of the Goal Manager: DIARC's flags and this implementation's
 * ({@code docs/service.md}, {@code docs/semantics.md#cli}). Flags are written with one dash as in DIARC; two
 * dashes work too.
 */
@Command(name = "goal-manager", mixinStandardHelpOptions = false, sortOptions = false,
        description = "Manages and executes the goals of robots and other agents.")
public final class Options {
    /** The environment variable that gives the token when {@code -token} is not given. */
    public static final String TOKEN_ENV = "GOAL_MANAGER_TOKEN";

    /** A command-line problem: the message is for the user. */
    public static final class UsageException extends RuntimeException {
        public UsageException(String message) {
            super(message);
        }
    }

    @Option(names = {"-agentname", "--agentname"}, paramLabel = "NAME", defaultValue = "self",
            description = "Name of the agent this Goal Manager is for: the default actor (default: ${DEFAULT-VALUE}).")
    String agentName;

    @Option(names = {"-badaction", "--badaction"}, paramLabel = "NAME",
            description = "Forbid the Goal Manager to use this action (repeatable).")
    List<String> badActions = new ArrayList<>();

    @Option(names = {"-badstate", "--badstate"}, paramLabel = "PREDICATE",
            description = "Forbid the Goal Manager to end up in a state described by the predicate (repeatable).")
    List<String> badStates = new ArrayList<>();

    @Option(names = {"-belief", "--belief"},
            description = "Register for belief notifications: log every change of the belief (logger 'belief', stderr).")
    boolean belief;

    @Option(names = {"-beliefargs", "--beliefargs"}, paramLabel = "ARGS",
            description = "Arguments for the embedded belief, one string: '-k FILE.pl' (or '-init FILE.pl') loads"
                    + " a Prolog file, repeatable inside the string, like -beliefinit; '-timeout MS', '-inferences N',"
                    + " '-solutions N', '-engines N' set the bounds of its Prolog queries (docs/belief.md).")
    String beliefArgs;

    @Option(names = {"-beliefcomponent", "--beliefcomponent"}, paramLabel = "NAME",
            description = "Accepted for compatibility and ignored with a warning: the belief is embedded in this process.")
    String beliefComponent;

    @Option(names = {"-dbfile", "--dbfile"}, paramLabel = "PATH",
            description = "Load an action script, or every .asl file under a folder, into the Action Database (repeatable).")
    List<Path> dbFiles = new ArrayList<>();

    @Option(names = {"-selector", "--selector"}, paramLabel = "CLASS",
            defaultValue = "io.goalmanager.selector.UtilitarianActionSelector",
            description = "Action Selector class (default: ${DEFAULT-VALUE}).")
    String selector;

    @Option(names = {"-editor", "--editor"}, description = "Show the Goal Manager GUI/editor.")
    boolean editor;

    @Option(names = {"-goal", "--goal"}, paramLabel = "PREDICATE",
            description = "Execute this goal as an initial goal (repeatable).")
    List<String> goals = new ArrayList<>();

    @Option(names = {"-beliefinit", "--beliefinit"}, paramLabel = "FILE.pl",
            description = "Load Prolog facts and rules into the belief at start (repeatable).")
    List<Path> beliefInit = new ArrayList<>();

    @Option(names = {"-component", "--component"}, paramLabel = "CLASS[@agent:NAME]",
            description = "Instantiate CLASS (no-argument constructor) and register its @Action methods, for agent NAME if given (repeatable).")
    List<String> components = new ArrayList<>();

    @Option(names = {"-once", "--once"}, description = "Run the -goals, wait until all have ended, print the report, exit.")
    boolean once;

    @Option(names = {"-check", "--check"}, description = "Check the -dbfile scripts, print every problem, run nothing.")
    boolean check;

    @Option(names = {"-strict", "--strict"},
            description = "With -check: every warning is an error (exit 2), for libraries that must load cleanly.")
    boolean strict;

    @Option(names = {"-port", "--port"}, paramLabel = "N",
            description = "Serve the HTTP API on this port (0: any free port, printed on stderr).")
    Integer port;

    @Option(names = {"-host", "--host"}, paramLabel = "ADDR", defaultValue = "127.0.0.1",
            description = "Address the HTTP API binds to (default: ${DEFAULT-VALUE}).")
    String host;

    @Option(names = {"-token", "--token"}, paramLabel = "SECRET",
            description = "Require 'Authorization: Bearer SECRET' on every HTTP request"
                    + " (default: the environment variable GOAL_MANAGER_TOKEN, if set).")
    String token;

    @Option(names = {"-allowscripts", "--allowscripts"},
            description = "Allow POST /scripts to load action scripts over HTTP (otherwise it answers 403).")
    boolean allowScripts;

    @Option(names = {"-allowhost", "--allowhost"}, paramLabel = "NAME[:PORT]",
            description = "Also answer requests whose Host header names NAME (a name the service is reached by through"
                    + " DNS or a proxy; * for any). Repeatable. Others than the bound address get 403.")
    List<String> allowHosts = new ArrayList<>();

    @Option(names = {"-alloworigin", "--alloworigin"}, paramLabel = "ORIGIN",
            description = "Let web pages of ORIGIN (http://ui.local:3000) call the HTTP API, with CORS headers."
                    + " Repeatable. Requests from other web pages get 403.")
    List<String> allowOrigins = new ArrayList<>();

    @Option(names = {"-grpcport", "--grpcport"}, paramLabel = "N",
            description = "Let components in other processes attach over gRPC on this port (0: any free port,"
                    + " printed on stderr); they need -token when one is set.")
    Integer grpcPort;

    @Option(names = {"-grpchost", "--grpchost"}, paramLabel = "ADDR", defaultValue = "127.0.0.1",
            description = "Address -grpcport binds to (default: ${DEFAULT-VALUE}; 0.0.0.0 for components on other machines).")
    String grpcHost;

    @Option(names = {"-grpccert", "--grpccert"}, paramLabel = "CERT.pem",
            description = "Serve -grpcport with TLS: the certificate chain (PEM), with -grpckey.")
    Path grpcCert;

    @Option(names = {"-grpckey", "--grpckey"}, paramLabel = "KEY.pem",
            description = "The private key (PKCS#8 PEM) of -grpccert.")
    Path grpcKey;

    @Option(names = {"-maxdepth", "--maxdepth"}, paramLabel = "N", defaultValue = "1000",
            description = "Limit of nested action calls (default: ${DEFAULT-VALUE}).")
    int maxDepth;

    @Option(names = {"-goalretention", "--goalretention"}, paramLabel = "N", defaultValue = "100000",
            description = "How many ended goals are remembered; older ones are forgotten (default: ${DEFAULT-VALUE}).")
    int goalRetention;

    @Option(names = {"-simretention", "--simretention"}, paramLabel = "N", defaultValue = "1000",
            description = "How many ended SIMULATE goals keep their simulated state; older ones stay listed but"
                    + " release it (0: none; default: ${DEFAULT-VALUE}).")
    int simRetention;

    @Option(names = {"-planner", "--planner"}, paramLabel = "none|pddl4j", defaultValue = "pddl4j",
            description = "Plan for goals no single permissible action reaches (default: ${DEFAULT-VALUE}).")
    String planner;

    @Option(names = {"-plantimeout", "--plantimeout"}, paramLabel = "MS", defaultValue = "2000",
            description = "Time bound of one planning call in milliseconds (default: ${DEFAULT-VALUE}).")
    long planTimeout;

    @Option(names = {"-maxreplans", "--maxreplans"}, paramLabel = "N", defaultValue = "3",
            description = "How often a goal is planned again after a step failed or the state changed (default: ${DEFAULT-VALUE}).")
    int maxReplans;

    @Option(names = {"-planout", "--planout"}, paramLabel = "DIR",
            description = "Write the PDDL domain and problem of every plan to DIR.")
    Path planOut;

    @Option(names = {"-help", "--help", "-h"}, usageHelp = true, description = "Show this help and exit.")
    boolean help;

    @Option(names = {"-version", "--version"}, versionHelp = true, description = "Show the version and exit.")
    boolean version;

    /** The HTTP flags given on the command line (they need -port). */
    private final List<String> serviceFlags = new ArrayList<>();
    /** The gRPC flags given on the command line (they need -grpcport). */
    private final List<String> grpcFlags = new ArrayList<>();

    /** Parses arguments; throws {@link UsageException} with a precise message on bad usage. */
    public static Options parse(String... args) {
        Options o = new Options();
        CommandLine cl = commandLine(o);
        try {
            CommandLine.ParseResult r = cl.parseArgs(args);
            for (String f : List.of("-host", "-token", "-allowscripts", "-allowhost", "-alloworigin")) {
                if (r.hasMatchedOption(f)) {
                    o.serviceFlags.add(f);
                }
            }
            if (o.token != null && o.token.isBlank()) {
                // an empty secret would silently turn authentication off
                throw new UsageException("-token needs a secret: an empty token would leave the HTTP API open"
                        + " (leave -token out for no token)");
            }
            for (String f : List.of("-grpchost", "-grpccert", "-grpckey")) {
                if (r.hasMatchedOption(f)) {
                    o.grpcFlags.add(f);
                }
            }
        } catch (CommandLine.UnmatchedArgumentException e) {
            List<String> unmatched = e.getUnmatched();
            String first = unmatched.isEmpty() ? "?" : unmatched.get(0);
            List<String> suggestions = e.getSuggestions();
            String hint = suggestions.isEmpty() ? "" : ", did you mean " + suggestions.get(0) + "?";
            throw new UsageException((first.startsWith("-") ? "unknown flag " : "unexpected argument ") + first + hint);
        } catch (CommandLine.ParameterException e) {
            // picocli names an option by its longest name (--port); DIARC's flags have one dash
            throw new UsageException(e.getMessage().replaceAll("'--([a-z]+)'", "-$1"));
        }
        return o;
    }

    static CommandLine commandLine(Options o) {
        CommandLine cl = new CommandLine(o);
        cl.setCaseInsensitiveEnumValuesAllowed(true);
        cl.setUnmatchedOptionsArePositionalParams(false);
        // -beliefargs "-history 5" or -beliefargs "-h": the value is the belief's, even when it looks like a flag
        cl.setAllowOptionsAsOptionParameters(true);
        return cl;
    }

    /** The usage text. */
    public static String usage() {
        return commandLine(new Options()).getUsageMessage();
    }

    public boolean helpRequested() {
        return help;
    }

    public boolean versionRequested() {
        return version;
    }

    public List<String> goals() {
        return goals;
    }

    /** {@code -host}, {@code -token}, {@code -allowscripts}, {@code -allowhost}, {@code -alloworigin} when given (they do nothing without {@code -port}). */
    public List<String> serviceFlagsGiven() {
        if (grpcPort != null && serviceFlags.contains("-token")) {
            List<String> l = new ArrayList<>(serviceFlags);
            l.remove("-token"); // remote components need it too
            return l;
        }
        return serviceFlags;
    }

    /** {@code -grpchost}, {@code -grpccert}, {@code -grpckey} when given (they do nothing without {@code -grpcport}). */
    public List<String> grpcFlagsGiven() {
        return grpcFlags;
    }

    /** A builder with everything these options set up (goals are not submitted). */
    public GoalManagerImpl.Builder toBuilder() {
        GoalManagerImpl.Builder b = GoalManagerImpl.builder().agentName(agentName).maxDepth(maxDepth);
        if (goalRetention < 1) {
            throw new UsageException("-goalretention must be at least 1: " + goalRetention);
        }
        if (simRetention < 0) {
            throw new UsageException("-simretention cannot be negative: " + simRetention
                    + " (0 keeps no simulated state after its goal ends)");
        }
        b.goalRetention(goalRetention).simulatedStateRetention(simRetention);
        b.planner(plannerSettings());
        for (String a : badActions) {
            b.badAction(a);
        }
        for (String s : badStates) {
            b.badState(s);
        }
        for (Path p : beliefInit) {
            b.beliefInit(p);
        }
        for (Path p : beliefArgFiles()) {
            b.beliefInit(p);
        }
        b.beliefLimits(beliefLimits());
        for (Path p : dbFiles) {
            b.dbFile(p);
        }
        if (grpcPort != null) {
            b.grpc(remoteConfig());
        }
        ClassLoader cl = Thread.currentThread().getContextClassLoader();
        b.selector(selectorInstance(cl));
        for (String c : components) {
            String cls = c;
            String group = null;
            int at = c.indexOf('@');
            if (at >= 0) {
                cls = c.substring(0, at);
                group = c.substring(at + 1);
                if (!group.startsWith("agent:")) {
                    throw new UsageException("-component " + c + ": the group after @ is agent:NAME");
                }
            }
            Object instance = instantiate(cls, cl, "-component");
            if (group == null) {
                b.component(instance);
            } else {
                b.component(instance, group);
            }
        }
        return b;
    }

    /** The gRPC flags as settings; the token is the HTTP API's ({@code -token} or {@code $GOAL_MANAGER_TOKEN}). */
    io.goalmanager.remote.RemoteConfig remoteConfig() {
        if ((grpcCert == null) != (grpcKey == null)) {
            throw new UsageException("-grpccert and -grpckey go together: TLS needs the certificate and its private key");
        }
        try {
            return io.goalmanager.remote.RemoteConfig.builder().host(grpcHost).port(grpcPort)
                    .token(token != null ? token : System.getenv(TOKEN_ENV))
                    .tls(grpcCert, grpcKey).build();
        } catch (IllegalArgumentException e) {
            throw new UsageException("-grpcport " + grpcPort + ": " + e.getMessage());
        }
    }

    /** The planner flags as settings. */
    PlannerSettings plannerSettings() {
        PlannerSettings.Kind kind;
        try {
            kind = PlannerSettings.Kind.parse(planner);
        } catch (IllegalArgumentException e) {
            throw new UsageException("-planner: " + e.getMessage());
        }
        if (planTimeout <= 0) {
            throw new UsageException("-plantimeout must be a positive number of milliseconds: " + planTimeout);
        }
        if (maxReplans < 0) {
            throw new UsageException("-maxreplans cannot be negative: " + maxReplans);
        }
        return PlannerSettings.defaults().withKind(kind).withTimeoutMillis(planTimeout).withMaxReplans(maxReplans)
                .withOutDir(planOut);
    }

    /**
     * Files named with {@code -k FILE} (or {@code -init FILE}) inside {@code -beliefargs}: DIARC's
     * "arguments for the belief", which in one process can only mean what to load into it (and
     * the bounds of its Prolog, below). Anything else is a usage error rather than silently dropped.
     */
    public List<Path> beliefArgFiles() {
        List<Path> out = new ArrayList<>();
        parseBeliefArgs(out);
        return out;
    }

    /**
     * The bounds of the belief's Prolog queries: the defaults, changed by {@code -timeout MS},
     * {@code -inferences N}, {@code -solutions N} and {@code -engines N} inside {@code -beliefargs}.
     */
    public PrologLimits beliefLimits() {
        return parseBeliefArgs(new ArrayList<>());
    }

    private PrologLimits parseBeliefArgs(List<Path> files) {
        PrologLimits limits = PrologLimits.DEFAULT;
        if (beliefArgs == null || beliefArgs.isBlank()) {
            return limits;
        }
        String[] parts = beliefArgs.trim().split("\\s+");
        for (int i = 0; i < parts.length; i++) {
            String a = parts[i];
            if (a.equals("-k") || a.equals("-init")) {
                if (i + 1 >= parts.length) {
                    throw new UsageException("-beliefargs: " + a + " needs a file name (-k FILE.pl)");
                }
                files.add(Path.of(parts[++i]));
            } else if (a.equals("-timeout") || a.equals("-inferences") || a.equals("-solutions") || a.equals("-engines")) {
                if (i + 1 >= parts.length) {
                    throw new UsageException("-beliefargs: " + a + " needs a positive whole number");
                }
                long n;
                try {
                    n = Long.parseLong(parts[++i]);
                } catch (NumberFormatException e) {
                    n = 0;
                }
                if (n < 1 || (!a.equals("-timeout") && !a.equals("-inferences") && n > Integer.MAX_VALUE)) {
                    throw new UsageException("-beliefargs: " + a + " needs a positive whole number, got '" + parts[i] + "'");
                }
                switch (a) {
                    case "-timeout":
                        limits = limits.withTimeoutMillis(n);
                        break;
                    case "-inferences":
                        limits = limits.withMaxInferences(n);
                        break;
                    case "-solutions":
                        limits = limits.withMaxSolutions((int) n);
                        break;
                    default:
                        limits = limits.withEngines((int) n);
                }
            } else {
                throw new UsageException("-beliefargs: unknown belief argument " + a
                        + " (the embedded belief takes -k FILE.pl, -init FILE.pl, -timeout MS, -inferences N,"
                        + " -solutions N, -engines N)");
            }
        }
        return limits;
    }

    private ActionSelector selectorInstance(ClassLoader cl) {
        String name = selector;
        if (name.endsWith(".UtilitarianActionSelector")) {
            name = "io.goalmanager.selector.UtilitarianActionSelector"; // DIARC's class name too
        }
        Object o = instantiate(name, cl, "-selector");
        if (!(o instanceof ActionSelector)) {
            throw new UsageException("-selector " + selector + " is not an " + ActionSelector.class.getName());
        }
        return (ActionSelector) o;
    }

    private static Object instantiate(String cls, ClassLoader cl, String flag) {
        try {
            Class<?> c = Class.forName(cls, true, cl);
            return c.getDeclaredConstructor().newInstance();
        } catch (ClassNotFoundException e) {
            throw new UsageException(flag + " " + cls + ": no such class on the class path"
                    + " (add its folder or jar to GOAL_MANAGER_CLASSPATH)");
        } catch (NoSuchMethodException e) {
            throw new UsageException(flag + " " + cls + ": the class needs a public no-argument constructor");
        } catch (ReflectiveOperationException | LinkageError e) {
            Throwable t = e.getCause() != null ? e.getCause() : e;
            throw new UsageException(flag + " " + cls + ": cannot create it: " + t);
        }
    }

    // ------------------------------------------------------------------ flags the command line reads

    /** {@code -allowhost}, each given. */
    public List<String> allowHosts() {
        return List.copyOf(allowHosts);
    }

    /** {@code -alloworigin}, each given. */
    public List<String> allowOrigins() {
        return List.copyOf(allowOrigins);
    }

    /** {@code -allowscripts}. */
    public boolean allowScripts() {
        return allowScripts;
    }

    /** {@code -belief}. */
    public boolean belief() {
        return belief;
    }

    /** {@code -beliefcomponent}. */
    public String beliefComponent() {
        return beliefComponent;
    }

    /** {@code -check}. */
    public boolean check() {
        return check;
    }

    /** {@code -dbfile}, each given. */
    public List<Path> dbFiles() {
        return List.copyOf(dbFiles);
    }

    /** {@code -editor}. */
    public boolean editor() {
        return editor;
    }

    /** {@code -host}. */
    public String host() {
        return host;
    }

    /** {@code -once}. */
    public boolean once() {
        return once;
    }

    /** {@code -port}. */
    public Integer port() {
        return port;
    }

    /** {@code -strict}. */
    public boolean strict() {
        return strict;
    }

    /** {@code -token}. */
    public String token() {
        return token;
    }
}
