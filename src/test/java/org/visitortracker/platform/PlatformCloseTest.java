package org.visitortracker.platform;

import org.junit.jupiter.api.Test;
import org.visitortracker.config.Settings;
import org.visitortracker.testing.Ports;

import java.util.HashSet;
import java.util.List;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

/**
 * Closing a main container stops the whole platform: JADE's AMS and DF threads (non-daemon) end with it.
 * Killing only the main container had left them alive, one pair per platform, until a later start hung.
 */
class PlatformCloseTest {

    private static Set<Thread> systemAgentThreads() {
        Set<Thread> s = new HashSet<>();
        for (Thread t : Thread.getAllStackTraces().keySet()) {
            if (t.isAlive() && (t.getName().equals("ams") || t.getName().equals("df"))) s.add(t);
        }
        return s;
    }

    @Test
    void closingTheMainContainerEndsTheAmsAndDfThreads() throws Exception {
        Set<Thread> before = systemAgentThreads();
        Platform p = Platform.start(PlatformConfig.from(Settings.empty()).withPort(Ports.free()));
        Set<Thread> started = systemAgentThreads();
        started.removeAll(before);
        assertEquals(2, started.size(), "one AMS and one DF thread: " + started);
        p.close();
        for (Thread t : List.copyOf(started)) {
            t.join(30_000);
            assertFalse(t.isAlive(), t.getName() + " still alive after close");
        }
    }
}
