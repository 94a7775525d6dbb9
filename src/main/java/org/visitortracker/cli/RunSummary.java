package org.visitortracker.cli;

import java.util.LinkedHashMap;
import java.util.Map;

/** summary.json of a run: the operator's figures up front, every role's own statistics after. */
final class RunSummary {
    private RunSummary() {}

    static Map<String, Object> of(String status, String mode, String sequence, double seconds,
                                  Map<String, Map<String, Object>> roles, String message) {
        Map<String, Object> s = new LinkedHashMap<>();
        int frames = intOf(roles, "vt-motion-detection", "frames");
        s.put("status", status);
        s.put("mode", mode);
        s.put("sequence", sequence);
        s.put("frames", frames);
        s.put("seconds", round(seconds));
        s.put("fps", seconds > 0 ? round(frames / seconds) : 0);
        s.put("visitors_total", intOf(roles, "vt-histogram", "visitors_total"));
        s.put("visitors_merged", intOf(roles, "vt-histogram", "visitors_merged"));
        s.put("visitors_present_max", intOf(roles, "vt-count", "visitors_present_max"));
        s.put("speed_alarms", intOf(roles, "vt-speed", "speed_alarms"));
        s.put("lost", intOf(roles, "vt-histogram", "lost"));
        s.put("recovered", intOf(roles, "vt-histogram", "recovered"));
        s.put("reconnects", intOf(roles, "vt-motion-detection", "reconnects"));
        Object err = roles.getOrDefault("vt-behaviour-prediction", Map.of()).get("mean_error_px");
        s.put("prediction_mean_error_px", err instanceof Number n && !Double.isNaN(n.doubleValue()) ? round(n.doubleValue()) : null);
        if (message != null) s.put("message", message);
        s.put("agents", roles);
        return s;
    }

    static int intOf(Map<String, Map<String, Object>> roles, String role, String key) {
        Object v = roles.getOrDefault(role, Map.of()).get(key);
        return v instanceof Number n ? n.intValue() : 0;
    }

    private static double round(double d) {
        return Math.round(d * 1000) / 1000.0;
    }
}
