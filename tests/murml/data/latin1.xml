<?xml version="1.0" encoding="ISO-8859-1"?>
<definition><utterance>
<specification>Schöne Grüße <time id="a"/> aus Köln <time id="b"/></specification>
<behaviorspec><gesture id="grüß"><affiliate onset="a" end="b" focus="Köln"/>
<constraints><static slot="HandShape" value="ASL5"/></constraints></gesture></behaviorspec>
</utterance></definition>
