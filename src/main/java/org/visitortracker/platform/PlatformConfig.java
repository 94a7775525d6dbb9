package org.visitortracker.platform;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;

/**
 * JADE platform settings, keys {@code platform.*}. The defaults listen on loopback only, with no HTTP
 * MTP: a tracker of visitors must not be reachable from the network unless an operator says so.
 */
public record PlatformConfig(String host, int port, boolean loopbackOnly, boolean httpMtp, String platformName,
                             boolean visitorAgentsInDf) {
    public static final String PREFIX = "platform.";

    public PlatformConfig {
        if (host == null || host.isBlank()) throw new ConfigException(PREFIX + "host", "must be a host name or address");
        if (loopbackOnly && !(host.equals("127.0.0.1") || host.equals("localhost") || host.equals("::1"))) {
            throw new ConfigException(PREFIX + "host", host + " is not a loopback address while platform.loopback-only=true");
        }
    }

    public static PlatformConfig from(Settings s) {
        return new PlatformConfig(
                s.getString(PREFIX + "host", "127.0.0.1"),
                s.getInt(PREFIX + "port", 1099, 1, 65535),
                s.getBoolean(PREFIX + "loopback-only", true),
                s.getBoolean(PREFIX + "http-mtp", false),
                s.getString(PREFIX + "name", "visitor-tracker"),
                true);
    }

    public PlatformConfig withPort(int p) {
        return new PlatformConfig(host, p, loopbackOnly, httpMtp, platformName, visitorAgentsInDf);
    }
}
