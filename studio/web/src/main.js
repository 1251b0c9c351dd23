// The page's entry: the editor beside the 3D view.
import './style.css';

document.getElementById('app').textContent = 'anygeo studio';
