package org.visitortracker.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** {@code bin/visitor-tracker}: run the tracker, score results. Exit 0 ok, 2 bad usage or input, 1 failure at run time. */
@Command(name = "visitor-tracker", mixinStandardHelpOptions = true, version = "visitor-tracker 0.1.0",
        description = "Multi-agent visitor tracking for open cultural places (JADE + OpenCV + H2).",
        subcommands = {RunCommand.class, ScoreCommand.class, RefineCommand.class, JoinCommand.class})
public final class Main implements Runnable {
    @Override
    public void run() {
        new CommandLine(this).usage(System.err);
    }

    public static int execute(String... args) {
        CommandLine cl = new CommandLine(new Main());
        cl.setParameterExceptionHandler((ex, a) -> {
            System.err.println("visitor-tracker: " + ex.getMessage());
            return 2;
        });
        cl.setExecutionExceptionHandler((ex, c, parsed) -> {
            System.err.println("visitor-tracker: " + (ex.getMessage() == null ? ex.toString() : ex.getMessage()));
            return 1;
        });
        return cl.execute(args);
    }

    public static void main(String[] args) {
        System.exit(execute(args));
    }
}
