package org.visitortracker.config;

/** A configuration value that cannot be used; the message names the key and what is allowed. */
public class ConfigException extends IllegalArgumentException {
    private final String key;

    public ConfigException(String key, String message) {
        super(key + ": " + message);
        this.key = key;
    }

    public String key() { return key; }
}
