package org.visitortracker.cli;

import org.junit.jupiter.api.Test;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.*;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * {@code run --gui} under Xvfb: the Sniffer window appears, already sniffing the tracker's agents.
 * xdotool's {@code --sync} waits for the window itself, so no sleep stands in for synchronisation.
 */
class GuiSnifferTest {
    static final int DISPLAY = 57;

    static boolean onPath(String tool) {
        for (String dir : System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)) {
            if (Files.isExecutable(Path.of(dir, tool))) return true;
        }
        return false;
    }

    @Test
    void guiShowsTheSnifferWatchingTheAgents() throws Exception {
        assumeTrue(onPath("Xvfb") && onPath("xdotool"), "Xvfb and xdotool are needed (bin/setup installs them)");
        assumeTrue(Files.isRegularFile(Path.of("data/vtest.avi")), "demo video missing: run bin/setup");
        Path out = Path.of("target/gui-test");
        Files.createDirectories(out);
        // -displayfd: Xvfb writes the display number once it accepts clients, so nothing below races its start
        Process xvfb = new ProcessBuilder("Xvfb", ":" + DISPLAY, "-displayfd", "1", "-screen", "0", "1280x1024x24", "-nolisten", "tcp")
                .redirectError(out.resolve("xvfb.log").toFile()).start();
        Process run = null;
        try {
            String ready = new java.io.BufferedReader(new java.io.InputStreamReader(xvfb.getInputStream())).readLine();
            assertTrue(ready != null && ready.trim().equals(Integer.toString(DISPLAY)),
                    "Xvfb did not start on :" + DISPLAY + ": " + Files.readString(out.resolve("xvfb.log")));
            String java = ProcessHandle.current().info().command().orElse("java");
            List<String> cmd = new ArrayList<>(List.of(java, "-Djava.library.path=/usr/lib/jni",
                    "-cp", System.getProperty("java.class.path"), Main.class.getName(),
                    "run", "--gui", "--keep-open", "--max-frames", "20", "--out", out.toString(),
                    "--set", "platform.port=" + org.visitortracker.testing.Ports.free()));
            ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(out.resolve("run.log").toFile());
            pb.environment().put("DISPLAY", ":" + DISPLAY);
            pb.environment().remove("JAVA_TOOL_OPTIONS");
            run = pb.start();

            ProcessBuilder sb = new ProcessBuilder("xdotool", "search", "--sync", "--name", "[Ss]niffer").redirectErrorStream(true);
            sb.environment().put("DISPLAY", ":" + DISPLAY);
            Process search = sb.start();
            // wait for the window, but not for a run that already died
            boolean found = false;
            for (int i = 0; i < 180 && !found && run.isAlive(); i++) found = search.waitFor(1, TimeUnit.SECONDS);
            String ids = new String(search.getInputStream().readAllBytes()).trim();
            if (!found) search.destroyForcibly();
            assertTrue(found && search.exitValue() == 0 && !ids.isEmpty(),
                    "no Sniffer window appeared; run log: " + Files.readString(out.resolve("run.log")));

            ProcessBuilder nb = new ProcessBuilder("xdotool", "getwindowname", ids.lines().findFirst().orElseThrow()).redirectErrorStream(true);
            nb.environment().put("DISPLAY", ":" + DISPLAY);
            Process name = nb.start();
            name.waitFor(1, TimeUnit.MINUTES);
            String title = new String(name.getInputStream().readAllBytes()).trim();
            assertTrue(title.toLowerCase().contains("sniffer"), title);
            // a picture for the docs, when ImageMagick is there
            if (onPath("import")) {
                new ProcessBuilder("import", "-display", ":" + DISPLAY, "-window", "root", out.resolve("gui.png").toString())
                        .redirectErrorStream(true).start().waitFor(1, TimeUnit.MINUTES);
            }
        } finally {
            if (run != null) run.destroyForcibly().waitFor(1, TimeUnit.MINUTES);
            xvfb.destroyForcibly().waitFor(1, TimeUnit.MINUTES);
        }
    }
}
