package org.visitortracker.agents;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.visitortracker.config.Settings;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.RunContext;
import org.visitortracker.pipeline.RunSpec;
import org.visitortracker.pipeline.SingleThreadRunner;
import org.visitortracker.platform.Platform;
import org.visitortracker.platform.PlatformConfig;

import org.visitortracker.store.VisitorStore;

import java.nio.file.Files;
import java.sql.Connection;
import java.sql.DriverManager;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.*;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * The agents spread over two JADE containers (as over two hosts, here both on loopback): the main
 * container keeps control and the store's writers, a joined container hosts the motion, search, position
 * and kinematics agents, each side with its own run context. Every message between them crosses JADE's
 * IMTP; the results must equal the one-thread run's.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class DistributedPlatformTest {
    static final int MAIN_PORT = org.visitortracker.testing.Ports.free(), PERIPHERAL_PORT = org.visitortracker.testing.Ports.free(), FRAMES = 60;
    static final Path VIDEO = Path.of("data/vtest.avi");
    static final List<String> HOME = List.of("control", "histogram", "count", "tracking", "prediction");
    static final List<String> AWAY = List.of("motion", "search", "position", "speed", "direction", "depth");

    Platform main, peripheral;
    Path dir;
    long runId;
    Map<String, Map<String, Object>> roles;

    ConfiguredPipeline pipeline() {
        // A low speed limit, so that the remote speed agent raises alarms in 60 frames.
        return new ConfiguredPipeline(new RunSpec(VIDEO.toString(), null, null, null, FRAMES),
                Settings.load(Path.of("agents.properties")).with("analysis.speed-limit", "0.8"));
    }

    @BeforeAll
    void run() throws Exception {
        assumeTrue(Files.isRegularFile(VIDEO), "demo video missing: run bin/setup");
        dir = Files.createTempDirectory("vt-distributed");
        PlatformConfig cfg = PlatformConfig.from(Settings.empty());
        main = Platform.start(cfg.withPort(MAIN_PORT));
        peripheral = Platform.join(cfg.withPort(PERIPHERAL_PORT), "127.0.0.1", MAIN_PORT);
        ConfiguredPipeline homePipeline = pipeline();
        try (VisitorStore store = VisitorStore.open(dir, VIDEO.toString(), homePipeline.sequenceName(), homePipeline.describe())) {
            runId = store.runId();
            RunContext home = new RunContext(homePipeline, store, dir.resolve("distributed.txt"), null);
            RunContext away = new RunContext(pipeline(), null, null, null);
            away.completeWhenEnded(AWAY);
            main.startTracker(home, HOME);
            peripheral.startTracker(away, AWAY);
            roles = home.done().get(5, TimeUnit.MINUTES);
            away.done().get(1, TimeUnit.MINUTES);
            store.finishRun(true, FRAMES, null);
        }
        SingleThreadRunner.run(new RunContext(pipeline(), null, dir.resolve("single.txt"), null));
    }

    @AfterAll
    void stop() {
        if (peripheral != null) peripheral.close();
        if (main != null) main.close();
    }

    @Test
    void agentsInTwoContainersComputeWhatOneThreadComputes() throws Exception {
        assertEquals(ControlAgent.ROLES, roles.keySet());
        assertEquals(FRAMES, ((Number) roles.get(Protocol.SVC_MOTION).get("frames")).intValue());
        List<String> lines = Files.readAllLines(dir.resolve("distributed.txt"));
        assertFalse(lines.isEmpty());
        assertEquals(Files.readAllLines(dir.resolve("single.txt")), lines);
    }

    @Test
    void alarmsOfTheRemoteSpeedAgentReachTheStore() throws Exception {
        int raised = ((Number) roles.get(Protocol.SVC_SPEED).get("speed_alarms")).intValue();
        assertTrue(raised > 0, "no speed alarm in " + FRAMES + " frames at 0.8 m/s");
        try (Connection c = DriverManager.getConnection("jdbc:h2:file:" + dir.resolve("store"), "sa", "")) {
            assertEquals(raised, AgentPipelineTest.count(c, "SELECT COUNT(*) FROM events WHERE type = 'SPEED_ALARM' AND run_id = " + runId));
        }
    }
}
