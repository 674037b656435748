// A Foxglove WebSocket server (npm @foxglove/ws-protocol on ws) that publishes scripted
// foxglove.SceneUpdate messages in JSON, for the tests of cliphud's Foxglove client and for
// trying `cliphud view --feed ws://127.0.0.1:PORT/scene` by hand.
//
// usage: node scripts/node/foxglove_scene_server.mjs [--modules DIR] [--port N] [--topic T]
//            [--rate HZ] [--hold S] [--drive S] [--speed M/S] [--gone S] [--readvertise]
//            [--decoys] [--exit-after S]
//   DIR: the node_modules folder holding @foxglove/ws-protocol and ws (default:
//   build/node/node_modules of this checkout, where `./dev.sh install` puts them)
//   --port 0 (the default) takes a free port. The first line on stdout is "port N" once the
//   server listens on 127.0.0.1; what happens after goes to stderr.
//
// The script, from the first subscription on, repeated (Foxglove axes: x forward, y left, z up;
// all at --rate messages per second, each entity stamped with the Unix time it was sent):
//   hold   S s: entity "car" (a 4.5 x 1.8 x 1.5 m cube, text "Car 1 (cycle N)" with N the
//          cycle from 0, metadata kind=vehicle)
//          stands at x = 30, y = -2, z = 0.75, turned by nothing
//   drive  S s: it drives along +x from x = 30 at --speed m/s
//   gone   S s: a deletion (type MATCHING_ID, id "car"), then messages without the car
// Entity "sign" (a cube at x = 50, y = 6, z = 2, lifetime 2 s) is in every message.
// --readvertise: after each cycle the channel is removed and added again (unadvertise, then
// advertise with a new channel id). --decoys: also advertise /scene in protobuf and a JSON
// channel /other of foxglove.SceneUpdate that publishes entity "decoy", which a client of
// /scene must not show. --exit-after: stop the server after S seconds.
//
// Exit codes: 0 stopped (by a signal or --exit-after), 2 usage, 3 the packages are missing.

import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const options = {
    modules: path.join(here, '..', '..', 'build', 'node', 'node_modules'),
    port: 0,
    topic: '/scene',
    rate: 20,
    hold: 0.5,
    drive: 2.0,
    speed: 20,
    gone: 1.0,
    readvertise: false,
    decoys: false,
    'exit-after': 0,
};
const args = process.argv.slice(2);
for (let i = 0; i < args.length; ++i) {
    const key = args[i].replace(/^--/, '');
    if (!(key in options) || !args[i].startsWith('--')) {
        console.error(`foxglove_scene_server: unknown option ${args[i]}`);
        process.exit(2);
    }
    if (typeof options[key] === 'boolean') {
        options[key] = true;
        continue;
    }
    const value = args[++i];
    if (value === undefined) {
        console.error(`foxglove_scene_server: ${args[i - 1]} needs a value`);
        process.exit(2);
    }
    options[key] = typeof options[key] === 'number' ? Number(value) : value;
    if (Number.isNaN(options[key])) {
        console.error(`foxglove_scene_server: ${args[i - 1]}: expected a number, got ${value}`);
        process.exit(2);
    }
}

let FoxgloveServer, WebSocketServer;
try {
    const require = createRequire(path.join(path.resolve(options.modules), 'cliphud.cjs'));
    ({ FoxgloveServer } = require('@foxglove/ws-protocol'));
    ({ WebSocketServer } = require('ws'));
} catch {
    console.error(`foxglove_scene_server: @foxglove/ws-protocol or ws is not installed in ` +
                  `${options.modules}: run ./dev.sh install (npm ci --prefix build/node on scripts/node)`);
    process.exit(3);
}

const sceneUpdateSchema = JSON.stringify({ title: 'foxglove.SceneUpdate', type: 'object' });
const server = new FoxgloveServer({ name: 'cliphud-test-scene' });
const sceneChannel = () =>
    server.addChannel({ topic: options.topic, encoding: 'json', schemaName: 'foxglove.SceneUpdate',
                        schema: sceneUpdateSchema, schemaEncoding: 'jsonschema' });
let channel = sceneChannel();
let other = null;
if (options.decoys) {
    server.addChannel({ topic: options.topic, encoding: 'protobuf', schemaName: 'foxglove.SceneUpdate',
                        schema: '', schemaEncoding: 'protobuf' });
    other = server.addChannel({ topic: '/other', encoding: 'json', schemaName: 'foxglove.SceneUpdate',
                                schema: sceneUpdateSchema, schemaEncoding: 'jsonschema' });
}

const stamp = (ms) => ({ sec: Math.floor(ms / 1000), nsec: Math.round((ms % 1000) * 1e6) % 1000000000 });
const pose = (x, y, z) => ({ position: { x, y, z }, orientation: { x: 0, y: 0, z: 0, w: 1 } });
const cube = (x, y, z, size, color) => ({ pose: pose(x, y, z), size, color });

function car(x, ms, n) {
    return {
        timestamp: stamp(ms), frame_id: 'map', id: 'car', lifetime: { sec: 0, nsec: 0 },
        frame_locked: false, metadata: [{ key: 'kind', value: 'vehicle' }],
        cubes: [cube(x, -2, 0.75, { x: 4.5, y: 1.8, z: 1.5 }, { r: 1, g: 0.3, b: 0.2, a: 1 })],
        texts: [{ pose: pose(x, -2, 2.2), billboard: true, font_size: 12, scale_invariant: true,
                  color: { r: 1, g: 1, b: 1, a: 1 }, text: `Car 1 (cycle ${n})` }],
        arrows: [], spheres: [], cylinders: [], lines: [], triangles: [], models: [],
    };
}

function sign(ms) {
    return {
        timestamp: stamp(ms), frame_id: 'map', id: 'sign', lifetime: { sec: 2, nsec: 0 },
        frame_locked: false, metadata: [{ key: 'label', value: 'Sign' }],
        cubes: [cube(50, 6, 2, { x: 0.2, y: 1, z: 1 }, { r: 0.2, g: 0.4, b: 1, a: 1 })],
    };
}

const publish = (chan, update, ms) =>
    server.sendMessage(chan, BigInt(Math.round(ms)) * 1000000n, Buffer.from(JSON.stringify(update)));

let started = null; // the script's clock starts at the first subscription
let cycle = 0;
let deleted = false;
function tick() {
    if (started === null) {
        return;
    }
    const ms = Date.now();
    const cycleSeconds = options.hold + options.drive + options.gone;
    const t = (ms - started) / 1000;
    const n = Math.floor(t / cycleSeconds);
    if (n !== cycle) {
        cycle = n;
        deleted = false;
        if (options.readvertise) {
            server.removeChannel(channel);
            channel = sceneChannel();
            console.error(`foxglove_scene_server: cycle ${n}: channel advertised again as ${channel}`);
        }
    }
    const s = t - n * cycleSeconds;
    const update = { deletions: [], entities: [sign(ms)] };
    if (s < options.hold + options.drive) {
        const x = 30 + options.speed * Math.max(0, s - options.hold);
        update.entities.unshift(car(x, ms, n));
    } else if (!deleted) {
        update.deletions.push({ timestamp: stamp(ms), type: 0, id: 'car' });
        deleted = true;
        console.error(`foxglove_scene_server: cycle ${n}: car deleted`);
    }
    publish(channel, update, ms);
    if (other !== null) {
        publish(other, { deletions: [], entities: [{ ...car(40, ms, n), id: 'decoy' }] }, ms);
    }
}

server.on('subscribe', (chanId) => {
    console.error(`foxglove_scene_server: channel ${chanId} subscribed`);
    if (started === null) {
        started = Date.now();
    }
});
server.on('error', (err) => console.error(`foxglove_scene_server: ${err}`));

const ws = new WebSocketServer({
    host: '127.0.0.1',
    port: options.port,
    handleProtocols: (protocols) => server.handleProtocols(protocols),
});
ws.on('listening', () => {
    console.log(`port ${ws.address().port}`);
    setInterval(tick, 1000 / options.rate);
});
ws.on('connection', (conn, req) => server.handleConnection(conn, `${req.socket.remoteAddress}:${req.socket.remotePort}`));
ws.on('error', (err) => {
    console.error(`foxglove_scene_server: ${err.message}`);
    process.exit(1);
});
const stop = () => {
    for (const client of ws.clients) {
        client.terminate();
    }
    ws.close(() => process.exit(0));
    setTimeout(() => process.exit(0), 500).unref();
};
process.on('SIGTERM', stop);
process.on('SIGINT', stop);
if (options['exit-after'] > 0) {
    setTimeout(stop, options['exit-after'] * 1000);
}
