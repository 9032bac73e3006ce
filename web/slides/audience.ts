// The slide view (the window the room sees).
import { startDeckWindow } from './windows';

startDeckWindow('maths3d-presentateur');
