// The bundle's entry: the page `arflow render --out X.html` writes (the viewer of recorded motions)
// or the live page of `arflow serve` (data.live), from the JSON the C++ side put in the page.
import { startLive } from './live.js';
import { startViewer } from './viewer.js';

const data = JSON.parse(document.getElementById('arflow-data').textContent);
if (data.live) startLive(data);
else startViewer(data);
