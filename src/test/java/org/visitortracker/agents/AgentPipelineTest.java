package org.visitortracker.agents;

import jade.wrapper.AgentController;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.visitortracker.config.Settings;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotRow;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.RunContext;
import org.visitortracker.pipeline.RunSpec;
import org.visitortracker.pipeline.SingleThreadRunner;
import org.visitortracker.platform.Platform;
import org.visitortracker.platform.PlatformConfig;
import org.visitortracker.store.VisitorStore;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.*;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * The whole platform on the first 150 frames of the demo video (PETS09-S2L1): results file, H2 rows,
 * the count, the documented messages, and the same results as the one-thread runner. One platform for
 * the class (a JADE shutdown takes seconds), on a free port of its own.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class AgentPipelineTest {
    static final int PORT = org.visitortracker.testing.Ports.free();
    static final int FRAMES = 150;
    static final Path VIDEO = Path.of("data/vtest.avi");

    Platform platform;
    Path dir;
    Map<String, Map<String, Object>> roles;
    RunContext ctx;
    ProbeAgent.Record probe = new ProbeAgent.Record();
    long runId;

    Settings settings() {
        // a low speed limit so that alarms flow too
        return Settings.load(Path.of("agents.properties")).with("analysis.speed-limit", "0.8");
    }

    @BeforeAll
    void runOnce() throws Exception {
        assumeTrue(Files.isRegularFile(VIDEO), "demo video missing: run bin/setup");
        dir = Files.createTempDirectory("vt-agents");
        platform = Platform.start(PlatformConfig.from(Settings.empty()).withPort(PORT));
        ConfiguredPipeline p = new ConfiguredPipeline(new RunSpec(VIDEO.toString(), null, null, null, FRAMES), settings());
        try (VisitorStore store = VisitorStore.open(dir, VIDEO.toString(), p.sequenceName(), p.describe())) {
            runId = store.runId();
            ctx = new RunContext(p, store, dir.resolve("agents.txt"), null);
            platform.startTracker(ctx);
            AgentController pc = platform.container().createNewAgent("probe", ProbeAgent.class.getName(), new Object[] {probe});
            pc.start();
            roles = ctx.done().get(5, TimeUnit.MINUTES);
            pc.putO2AObject("count?", AgentController.ASYNC);
            store.finishRun(true, FRAMES, null);
        }
        ConfiguredPipeline p2 = new ConfiguredPipeline(new RunSpec(VIDEO.toString(), null, null, null, FRAMES), settings());
        SingleThreadRunner.run(new RunContext(p2, null, dir.resolve("single.txt"), null));
    }

    @AfterAll
    void stop() {
        if (platform != null) platform.close();
    }

    @Test
    void resultsFileCoversTheFramesAndEqualsTheOneThreadRun() throws Exception {
        List<MotRow> rows = MotFile.read(dir.resolve("agents.txt"));
        assertFalse(rows.isEmpty());
        assertTrue(rows.stream().allMatch(r -> r.frame() >= 1 && r.frame() <= FRAMES && r.id() >= 1));
        assertTrue(rows.stream().map(MotRow::frame).distinct().count() > FRAMES / 2, "visitors tracked in most frames");
        assertEquals(Files.readAllLines(dir.resolve("single.txt")), Files.readAllLines(dir.resolve("agents.txt")),
                "agents and one thread must compute the same thing");
    }

    @Test
    void everyRoleReportedAndTheCountAddsUp() {
        assertEquals(ControlAgent.ROLES, roles.keySet());
        // ids: every id given, including those merged into the visitor they turned out to be
        int registered = ((Number) roles.get(Protocol.SVC_HISTOGRAM).get("visitors_total")).intValue();
        int ids = registered + ((Number) roles.get(Protocol.SVC_HISTOGRAM).get("visitors_merged")).intValue();
        Map<String, Object> count = roles.get(Protocol.SVC_COUNT);
        assertTrue(registered >= 5 && registered < 100, "visitors registered in 150 frames of PETS09: " + registered);
        assertEquals(ids, ((Number) count.get("arrivals")).intValue());
        int present = ((Number) count.get("present_at_end")).intValue();
        assertEquals(ids - ((Number) count.get("departures")).intValue(), present);
        assertTrue(((Number) count.get("visitors_present_max")).intValue() >= present);
        assertEquals(0, ((Number) roles.get(Protocol.SVC_TRACKING).get("unjoined_frames")).intValue());
    }

    @Test
    void storeHoldsVisitorsPathsEventsPredictionsAndTheRun() throws Exception {
        List<MotRow> rows = MotFile.read(dir.resolve("agents.txt"));
        int registered = ((Number) roles.get(Protocol.SVC_HISTOGRAM).get("visitors_total")).intValue()
                + ((Number) roles.get(Protocol.SVC_HISTOGRAM).get("visitors_merged")).intValue(); // every id given
        try (Connection c = DriverManager.getConnection("jdbc:h2:file:" + dir.resolve("store"), "sa", "")) {
            assertEquals(registered, count(c, "SELECT COUNT(*) FROM visitors WHERE run_id = " + runId));
            assertEquals(registered, count(c, "SELECT COUNT(*) FROM visitors WHERE histogram IS NOT NULL AND run_id = " + runId),
                    "every visitor has its histogram");
            assertEquals(rows.size(), count(c, "SELECT COUNT(*) FROM path_points WHERE run_id = " + runId));
            assertEquals(rows.size(), count(c, "SELECT COUNT(*) FROM path_points WHERE ground_x IS NOT NULL AND depth IS NOT NULL AND run_id = " + runId),
                    "PETS09 is calibrated: every path point has a ground position and a depth");
            assertEquals(registered, count(c, "SELECT COUNT(*) FROM events WHERE type = 'ARRIVAL' AND run_id = " + runId));
            assertEquals(((Number) roles.get(Protocol.SVC_HISTOGRAM).get("visitors_merged")).intValue(),
                    count(c, "SELECT COUNT(*) FROM events WHERE type = 'DEPARTURE' AND detail LIKE 'merged into visitor %' AND run_id = " + runId));
            assertTrue(count(c, "SELECT COUNT(*) FROM events WHERE type = 'SPEED_ALARM' AND run_id = " + runId) > 0);
            assertTrue(count(c, "SELECT COUNT(*) FROM predictions WHERE run_id = " + runId) > 0);
            try (ResultSet rs = c.createStatement().executeQuery("SELECT status FROM runs WHERE id = " + runId)) {
                rs.next();
                assertEquals("FINISHED", rs.getString(1));
            }
        }
    }

    @Test
    void documentedMessagesFlow() throws Exception {
        Map<String, Long> sent = ctx.messagesSent();
        for (String o : Set.of(Protocol.FRAME, Protocol.FRAME_DONE, Protocol.ASSOCIATE, Protocol.SEARCH, Protocol.TRACKS,
                Protocol.POSITIONS, Protocol.KINEMATICS, Protocol.ALARM, Protocol.COUNT, Protocol.PATH, Protocol.DEPART,
                Protocol.END, Protocol.DONE)) {
            assertTrue(sent.getOrDefault(o, 0L) > 0, o + " was never sent: " + sent);
        }
        assertEquals(FRAMES, sent.get(Protocol.FRAME));
        assertEquals(FRAMES + 1, sent.get(Protocol.ASSOCIATE) / 2, "a request and a reply per frame, and the end-of-stream pair");
        String protocolDoc = Files.readString(Path.of("docs/protocol.md"));
        for (String o : sent.keySet()) assertTrue(protocolDoc.contains(o), o + " is not in docs/protocol.md");
        assertTrue(probe.informs.getOrDefault(Protocol.COUNT, new java.util.concurrent.atomic.AtomicInteger()).get() > 0, "count subscription");
        assertTrue(probe.informs.getOrDefault(Protocol.PATH, new java.util.concurrent.atomic.AtomicInteger()).get() > 0, "path subscription");
        assertTrue(probe.informs.getOrDefault(Protocol.ALARM, new java.util.concurrent.atomic.AtomicInteger()).get() > 0, "alarm subscription");
        String reply = probe.countReply.get(1, TimeUnit.MINUTES);
        assertTrue(reply.contains("\"present\""), reply);
    }

    /** Nothing of this JVM listens beyond loopback: every LISTEN socket it owns is bound to 127.0.0.1 or ::1. */
    @Test
    void nothingListensBeyondLoopback() throws Exception {
        assumeTrue(Files.isDirectory(Path.of("/proc/self/fd")), "Linux /proc needed");
        Set<String> inodes = new java.util.HashSet<>();
        try (var fds = Files.list(Path.of("/proc/self/fd"))) {
            for (Path fd : (Iterable<Path>) fds::iterator) {
                try {
                    String t = Files.readSymbolicLink(fd).toString();
                    if (t.startsWith("socket:[")) inodes.add(t.substring(8, t.length() - 1));
                } catch (java.io.IOException gone) {
                    // closed while listing
                }
            }
        }
        int listening = 0;
        for (String table : List.of("/proc/self/net/tcp", "/proc/self/net/tcp6")) {
            Path f = Path.of(table);
            if (!Files.exists(f)) continue;
            for (String line : Files.readAllLines(f).subList(1, Files.readAllLines(f).size())) {
                String[] c = line.trim().split("\\s+");
                if (!c[3].equals("0A") || !inodes.contains(c[9])) continue; // 0A = LISTEN
                listening++;
                String addr = c[1].substring(0, c[1].indexOf(':'));
                boolean loopback = addr.equals("0100007F") || addr.equals("00000000000000000000000001000000")
                        || addr.equals("0000000000000000FFFF00000100007F"); // 127.0.0.1, ::1, ::ffff:127.0.0.1
                assertTrue(loopback, "a socket of ours listens on " + c[1] + " (" + table + ")");
            }
        }
        assertTrue(listening >= 1, "the JADE main container should listen (on loopback)");
    }

    static int count(Connection c, String sql) throws Exception {
        try (ResultSet rs = c.createStatement().executeQuery(sql)) {
            rs.next();
            return rs.getInt(1);
        }
    }
}
