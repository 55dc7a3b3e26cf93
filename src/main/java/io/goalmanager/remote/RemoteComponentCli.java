package io.goalmanager.remote;

import picocli.CommandLine;

import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * The command line of {@link RemoteComponent#main}: attaches a component class, prints when it
 * attaches and loses the Goal Manager, and runs until SIGTERM/SIGINT.
 */
final class RemoteComponentCli {
    private RemoteComponentCli() {
    }

    @CommandLine.Command(name = "remote-component", sortOptions = false,
            description = "Attaches an annotated component to a Goal Manager in another process (gRPC).")
    static final class Cli {
        @CommandLine.Parameters(index = "0", paramLabel = "HOST:PORT", description = "The Goal Manager's -grpcport.")
        String target;

        @CommandLine.Parameters(index = "1", paramLabel = "CLASS", description = "Component class (no-argument constructor).")
        String className;

        @CommandLine.Option(names = {"-agent", "--agent"}, paramLabel = "NAME",
                description = "Make the primitives this agent's (group agent:NAME).")
        String agent;

        @CommandLine.Option(names = {"-name", "--name"}, paramLabel = "NAME",
                description = "The component's name (default: the class name).")
        String name;

        @CommandLine.Option(names = {"-token", "--token"}, paramLabel = "SECRET",
                description = "The Goal Manager's token (default: the environment variable GOAL_MANAGER_TOKEN).")
        String token;

        @CommandLine.Option(names = {"-tls", "--tls"}, description = "Connect with TLS.")
        boolean tls;

        @CommandLine.Option(names = {"-trust", "--trust"}, paramLabel = "CERT.pem",
                description = "Trust these certificates (implies -tls; default: the system's).")
        Path trust;

        @CommandLine.Option(names = {"-suspendable", "--suspendable"}, paramLabel = "ACTION",
                description = "An action that pauses while its goal is suspended (repeatable).")
        List<String> suspendable = new ArrayList<>();

        @CommandLine.Option(names = {"-help", "--help", "-h"}, usageHelp = true, description = "Show this help.")
        boolean help;
    }

    /** The command line; returns the exit code once the component stopped (never, until a signal, when all is well). */
    static int run(String[] args, PrintStream err) {
        Cli o = new Cli();
        CommandLine cl = new CommandLine(o);
        try {
            cl.parseArgs(args);
        } catch (CommandLine.ParameterException e) {
            err.println("remote-component: " + e.getMessage());
            err.println(cl.getUsageMessage());
            return 2;
        }
        if (o.help) {
            err.print(cl.getUsageMessage());
            return 0;
        }
        Object instance;
        try {
            Class<?> c = Class.forName(o.className, true, Thread.currentThread().getContextClassLoader());
            instance = c.getDeclaredConstructor().newInstance();
        } catch (ClassNotFoundException e) {
            err.println("remote-component: " + o.className + ": no such class on the class path");
            return 2;
        } catch (ReflectiveOperationException | LinkageError e) {
            Throwable t = e.getCause() != null ? e.getCause() : e;
            err.println("remote-component: cannot create " + o.className + " (it needs a public no-argument"
                    + " constructor): " + t);
            return 2;
        }
        RemoteComponent.Builder b = RemoteComponent.builder(o.target, instance).token(o.token != null ? o.token : System.getenv("GOAL_MANAGER_TOKEN"))
                .suspendable(o.suspendable.toArray(new String[0]));
        if (o.agent != null) {
            b.groups("agent:" + o.agent);
        }
        if (o.name != null) {
            b.name(o.name);
        }
        if (o.trust != null) {
            b.tls(o.trust);
        } else if (o.tls) {
            b.tls();
        }
        b.listener(new RemoteComponent.Listener() {
            private String last;

            @Override
            public void attached(String target, int actions, List<String> warnings) {
                last = null;
                err.println("remote-component: attached " + instance.getClass().getName() + " (" + actions
                        + " actions) to " + target);
                err.flush();
            }

            @Override
            public void lost(String reason, boolean retrying) {
                if (reason.equals(last)) {
                    return; // said once, not at every attempt
                }
                last = reason;
                err.println("remote-component: " + (retrying ? "not attached (" + reason + "); trying again"
                        : "refused by the Goal Manager: " + reason));
                err.flush();
            }
        });
        RemoteComponent rc;
        try {
            rc = b.attach();
        } catch (IllegalArgumentException | UncheckedIOException e) {
            err.println("remote-component: " + e.getMessage());
            return 2;
        }
        // SIGTERM / SIGINT: detach (running calls are interrupted), then exit 0
        Runtime.getRuntime().addShutdownHook(new Thread(rc::close, "remote-component-shutdown"));
        try {
            rc.awaitStopped(Long.MAX_VALUE, TimeUnit.DAYS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        return rc.getRefusal() != null ? 2 : 0;
    }
}
