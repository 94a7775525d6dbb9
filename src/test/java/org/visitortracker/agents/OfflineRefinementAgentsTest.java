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

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * The offline refinement ({@code tracker.interpolate=true}) through the agents: PETS09-S2L1's det.txt
 * boxes, no frames. The agents' results must equal the one-thread run's, and differ from the online ones.
 * One platform for the class, on a free port of its own.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class OfflineRefinementAgentsTest {
    static final int PORT = org.visitortracker.testing.Ports.free();
    static final Path SEQ = Path.of(System.getProperty("mot.root", "../shared/mot15/train")).resolve("PETS09-S2L1");

    Platform platform;
    Path dir;

    ConfiguredPipeline pipeline(boolean offline) {
        Settings s = Settings.load(Path.of("agents.properties")).with("tracker.interpolate", Boolean.toString(offline));
        return new ConfiguredPipeline(new RunSpec(null, SEQ.resolve("det/det.txt"), SEQ.resolve("seqinfo.ini"), "PETS09-S2L1", 0), s);
    }

    @BeforeAll
    void runOnce() throws Exception {
        assumeTrue(Files.isRegularFile(SEQ.resolve("det/det.txt")), "MOT15 not found at " + SEQ);
        dir = Files.createTempDirectory("vt-offline");
        platform = Platform.start(PlatformConfig.from(Settings.empty()).withPort(PORT));
        RunContext ctx = new RunContext(pipeline(true), null, dir.resolve("agents.txt"), null);
        platform.startTracker(ctx);
        ctx.done().get(5, TimeUnit.MINUTES);
        SingleThreadRunner.run(new RunContext(pipeline(true), null, dir.resolve("single.txt"), null));
        SingleThreadRunner.run(new RunContext(pipeline(false), null, dir.resolve("online.txt"), null));
    }

    @AfterAll
    void stop() {
        if (platform != null) platform.close();
    }

    @Test
    void theAgentsRefineAsTheOneThreadRunDoes() throws Exception {
        var agents = Files.readAllLines(dir.resolve("agents.txt"));
        assertFalse(agents.isEmpty());
        assertEquals(Files.readAllLines(dir.resolve("single.txt")), agents);
        var online = Files.readAllLines(dir.resolve("online.txt"));
        assertNotEquals(online, agents, "the refinement changed nothing");
        assertTrue(agents.size() > online.size(), "gaps filled: " + agents.size() + " lines against " + online.size());
    }
}
