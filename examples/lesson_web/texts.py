"""The lesson's words, in English and in Spanish (the language of the
lesson in shared/seed). Each chapter has a title, a body (HTML), and where
the lesson simplifies, what the specification (OpenGL 2.1, 2.14.1) does.
"""

UI = {
    "en": {
        "title": "Lighting and shading in OpenGL",
        "subtitle": "An interactive lesson, drawn by ilumina. Click the image to see why a pixel has its colour.",
        "code": "The GL calls that draw this image",
        "shapes": "The shapes (compiled once into display lists)",
        "rendering": "rendering…",
        "rendered": "rendered in %s ms",
        "click": "Click a pixel of the image to explain it.",
        "explain": "Why this pixel has its colour",
        "spec": "What the specification says",
        "language": "Español",
        "vertex": "vertex",
        "weight": "weight",
        "emission": "emission",
        "scene_ambient": "global ambient × material ambient",
        "light": "light",
        "ambient": "ambient",
        "diffuse": "diffuse",
        "specular": "specular",
        "attenuation": "attenuation",
        "spot": "spot",
        "adds": "adds att × spot × (…)",
        "sum": "sum",
        "clamped": "clamped",
        "outside": "outside the cone: adds nothing",
        "written_by": "written last by",
        "nothing": "nothing has drawn this pixel",
        "pixel": "pixel",
        "fragment": "fragment",
        "interpolated": "interpolated",
        "blend": "blended with what was there",
        "depth": "depth test passed",
        "front": "front face",
        "back": "back face",
        "unlit": "lighting off: the colour is glColor",
        "clipped": "made by clipping",
        "full_text": "The whole explanation, as ilumina-explain prints it",
        "writers": {"triangle": "a triangle", "line": "a line", "point": "a point", "clear": "glClear",
                    "bitmap": "glBitmap", "draw_pixels": "glDrawPixels", "copy_pixels": "glCopyPixels",
                    "accum": "glAccum"},
        "shading": {"smooth": "smooth shading", "flat": "flat shading"},
    },
    "es": {
        "title": "Iluminación y sombreado en OpenGL",
        "subtitle": "Una lección interactiva, dibujada por ilumina. Haga clic en la imagen para ver por qué un píxel tiene su color.",
        "code": "Las llamadas GL que dibujan esta imagen",
        "shapes": "Las figuras (compiladas una vez en listas de visualización)",
        "rendering": "dibujando…",
        "rendered": "dibujada en %s ms",
        "click": "Haga clic en un píxel de la imagen para explicarlo.",
        "explain": "Por qué este píxel tiene su color",
        "spec": "Lo que dice la especificación",
        "language": "English",
        "vertex": "vértice",
        "weight": "peso",
        "emission": "emisión",
        "scene_ambient": "ambiente global × ambiente del material",
        "light": "luz",
        "ambient": "ambiente",
        "diffuse": "difusa",
        "specular": "especular",
        "attenuation": "atenuación",
        "spot": "foco",
        "adds": "suma aten. × foco × (…)",
        "sum": "suma",
        "clamped": "recortada",
        "outside": "fuera del cono: no suma nada",
        "written_by": "escrito por última vez por",
        "nothing": "nada ha dibujado este píxel",
        "pixel": "píxel",
        "fragment": "fragmento",
        "interpolated": "interpolado",
        "blend": "mezclado con lo que había",
        "depth": "pasó la prueba de profundidad",
        "front": "cara anterior",
        "back": "cara posterior",
        "unlit": "iluminación apagada: el color es glColor",
        "clipped": "creado por el recorte",
        "full_text": "La explicación completa, como la imprime ilumina-explain",
        "writers": {"triangle": "un triángulo", "line": "una línea", "point": "un punto", "clear": "glClear",
                    "bitmap": "glBitmap", "draw_pixels": "glDrawPixels", "copy_pixels": "glCopyPixels",
                    "accum": "glAccum"},
        "shading": {"smooth": "sombreado suave", "flat": "sombreado plano"},
    },
}

LABELS = {
    "en": {
        "lighting": "GL_LIGHTING", "light0": "GL_LIGHT0", "light1": "GL_LIGHT1 (blue)",
        "refl_r": "diffuse reflectivity, red", "refl_g": "diffuse reflectivity, green",
        "refl_b": "diffuse reflectivity, blue", "light_r": "light's diffuse, red", "light_g": "light's diffuse, green",
        "light_b": "light's diffuse, blue", "emission_r": "emission, red", "emission_g": "emission, green",
        "emission_b": "emission, blue", "global": "global ambient (grey)", "ambient": "light's ambient",
        "diffuse": "light's diffuse", "specular": "light's specular", "shininess": "GL_SHININESS",
        "local_viewer": "GL_LIGHT_MODEL_LOCAL_VIEWER", "azimuth": "light azimuth (degrees)",
        "elevation": "light elevation (degrees)", "constant": "GL_CONSTANT_ATTENUATION",
        "linear": "GL_LINEAR_ATTENUATION", "quadratic": "GL_QUADRATIC_ATTENUATION", "height": "light height",
        "cutoff": "GL_SPOT_CUTOFF (degrees)", "exponent": "GL_SPOT_EXPONENT", "tilt": "spot direction, x",
        "no_cone": "cutoff 180 (no cone)", "alpha": "material diffuse alpha", "blend": "GL_BLEND",
        "scale": "glScalef", "fix": "normal fix", "model": "glShadeModel", "slices": "sphere slices",
        "two_side": "GL_LIGHT_MODEL_TWO_SIDE", "face": "glMaterial face", "mat_r": "that face's diffuse, red",
        "mat_g": "that face's diffuse, green", "mat_b": "that face's diffuse, blue",
    },
    "es": {
        "lighting": "GL_LIGHTING", "light0": "GL_LIGHT0", "light1": "GL_LIGHT1 (azul)",
        "refl_r": "reflectividad difusa, rojo", "refl_g": "reflectividad difusa, verde",
        "refl_b": "reflectividad difusa, azul", "light_r": "difusa de la luz, rojo", "light_g": "difusa de la luz, verde",
        "light_b": "difusa de la luz, azul", "emission_r": "emisión, rojo", "emission_g": "emisión, verde",
        "emission_b": "emisión, azul", "global": "ambiente global (gris)", "ambient": "ambiente de la luz",
        "diffuse": "difusa de la luz", "specular": "especular de la luz", "shininess": "GL_SHININESS",
        "local_viewer": "GL_LIGHT_MODEL_LOCAL_VIEWER", "azimuth": "azimut de la luz (grados)",
        "elevation": "elevación de la luz (grados)", "constant": "GL_CONSTANT_ATTENUATION",
        "linear": "GL_LINEAR_ATTENUATION", "quadratic": "GL_QUADRATIC_ATTENUATION", "height": "altura de la luz",
        "cutoff": "GL_SPOT_CUTOFF (grados)", "exponent": "GL_SPOT_EXPONENT", "tilt": "dirección del foco, x",
        "no_cone": "corte 180 (sin cono)", "alpha": "alfa difuso del material", "blend": "GL_BLEND",
        "scale": "glScalef", "fix": "corrección de normales", "model": "glShadeModel", "slices": "divisiones de la esfera",
        "two_side": "GL_LIGHT_MODEL_TWO_SIDE", "face": "cara de glMaterial", "mat_r": "difusa de esa cara, rojo",
        "mat_g": "difusa de esa cara, verde", "mat_b": "difusa de esa cara, azul",
    },
}

HALF_VECTOR = {
    "en": "The specular term uses the half vector: (n·ĥ)^shininess, where ĥ is the unit vector halfway between VP (towards "
          "the light) and the direction to the eye, which is (0, 0, 1) unless GL_LIGHT_MODEL_LOCAL_VIEWER is on. The "
          "term is zero where n·VP ≤ 0 (the factor f).",
    "es": "El término especular usa el vector intermedio: (n·ĥ)^brillo, donde ĥ es el vector unitario a medio camino entre VP "
          "(hacia la luz) y la dirección al ojo, que es (0, 0, 1) salvo con GL_LIGHT_MODEL_LOCAL_VIEWER. El término es cero "
          "donde n·VP ≤ 0 (el factor f).",
}

WHOLE_LIGHT = {
    "en": "Attenuation and the spot factor multiply the light's whole contribution, ambient included: "
          "att × spot × (ambient + diffuse + specular). A vertex outside the cone gets nothing from the light, not even "
          "its ambient.",
    "es": "La atenuación y el factor de foco multiplican toda la contribución de la luz, el ambiente incluido: "
          "aten. × foco × (ambiente + difusa + especular). Un vértice fuera del cono no recibe nada de la luz, ni siquiera "
          "su ambiente.",
}

CHAPTERS = {
    "enable": {
        "en": ("The enable/disable state",
               "<p>GL's features are switched with <code>glEnable(GLenum)</code> and <code>glDisable(GLenum)</code>, and "
               "read back with <code>glIsEnabled(GLenum)</code>. Lighting needs <code>GL_LIGHTING</code> and each light "
               "its own <code>GL_LIGHTi</code>. With <code>GL_LIGHTING</code> off the vertex takes the current "
               "<code>glColor</code>; with it on, the colour is computed from the lights and the material.</p>", None),
        "es": ("Habilitar y deshabilitar estados",
               "<p>Las funciones de GL se encienden con <code>glEnable(GLenum)</code> y se apagan con "
               "<code>glDisable(GLenum)</code>; <code>glIsEnabled(GLenum)</code> consulta su estado. La iluminación "
               "necesita <code>GL_LIGHTING</code> y cada luz su <code>GL_LIGHTi</code>. Sin <code>GL_LIGHTING</code> el "
               "vértice toma el <code>glColor</code> actual; con él, el color se calcula a partir de las luces y el "
               "material.</p>", None),
    },
    "reflectivity": {
        "en": ("Reflectivity",
               "<p>A material's <em>reflectivity</em> is the fraction of light it reflects, one number in [0, 1] for each "
               "of red, green and blue. It is not a colour: what you see is the product of the light's colour and the "
               "reflectivity, channel by channel. Make the light blue and the orange sphere goes dark.</p>", None),
        "es": ("Reflectividad",
               "<p>La <em>reflectividad</em> de un material es el porcentaje de luz que refleja, un valor en [0, 1] para "
               "cada componente rojo, verde y azul. ¡No es un color! Lo que se ve es el producto del color de la luz por "
               "la reflectividad, componente a componente. Con una luz azul la esfera naranja se oscurece.</p>", None),
    },
    "emission": {
        "en": ("Emission and global ambient",
               "<p>A vertex's colour starts with the material's emission, plus the global ambient light "
               "(<code>GL_LIGHT_MODEL_AMBIENT</code>) times the material's ambient reflectivity, then adds each light. "
               "Turn the light off: what is left is emission + global ambient × ambient, the same on every vertex. "
               "Emission lights nothing else in the scene.</p>", None),
        "es": ("Emisión y ambiente global",
               "<p>El color de un vértice empieza por la emisión del material, más la luz ambiente global "
               "(<code>GL_LIGHT_MODEL_AMBIENT</code>) por la reflectividad ambiente del material, y luego suma cada luz. "
               "Apague la luz: queda emisión + ambiente global × ambiente, igual en todos los vértices. La emisión no "
               "ilumina a los demás objetos.</p>", None),
    },
    "ads": {
        "en": ("Ambient, diffuse and specular",
               "<p>Each light adds three terms: ambient (light ambient × material ambient), diffuse (light diffuse × "
               "material diffuse × n·VP) and specular (light specular × material specular × a dot product raised to "
               "the shininess). Higher shininess makes a smaller, sharper highlight.</p>", HALF_VECTOR),
        "es": ("Ambiente, difusa y especular",
               "<p>Cada luz suma tres términos: ambiente (ambiente de la luz × ambiente del material), difusa (difusa de "
               "la luz × difusa del material × n·VP) y especular (especular de la luz × especular del material × un "
               "producto interno elevado al brillo). Más brillo da un reflejo más pequeño y nítido.</p>", HALF_VECTOR),
    },
    "dot": {
        "en": ("Normalised vectors and the clamped dot product",
               "<p>The diffuse term uses n·VP, the dot product of the normal with the <strong>normalised</strong> vector "
               "from the vertex to the light. Where it is negative the surface faces away, and GL uses zero instead: "
               "move the light and watch the dark side. Click a pixel there: n·VP is negative and the diffuse term "
               "is 0.</p>", None),
        "es": ("Vectores normalizados y el producto interno recortado",
               "<p>La componente difusa usa n·VP, el producto interno de la normal con el vector <strong>normalizado"
               "</strong> del vértice hacia la luz. Donde es negativo la superficie no mira a la luz y GL usa cero: mueva "
               "la luz y observe el lado oscuro. Haga clic allí: n·VP es negativo y la difusa es 0.</p>", None),
    },
    "attenuation": {
        "en": ("Attenuation",
               "<p>A positional light (w ≠ 0) can fade with distance d: its contribution is multiplied by "
               "1 / (k<sub>c</sub> + k<sub>l</sub> d + k<sub>q</sub> d²). The defaults (1, 0, 0) mean no attenuation. "
               "Directional lights are never attenuated.</p>", WHOLE_LIGHT),
        "es": ("Atenuación",
               "<p>Una luz posicional (w ≠ 0) puede atenuarse con la distancia d: su contribución se multiplica por "
               "1 / (k<sub>c</sub> + k<sub>l</sub> d + k<sub>q</sub> d²). Los valores iniciales (1, 0, 0) indican que no "
               "hay atenuación. Las luces direccionales nunca se atenúan.</p>", WHOLE_LIGHT),
    },
    "spot": {
        "en": ("Spot cutoff and exponent",
               "<p>A spotlight lights only the cone within <code>GL_SPOT_CUTOFF</code> degrees of "
               "<code>GL_SPOT_DIRECTION</code> (180, the default, means no cone). Inside, the light is multiplied by "
               "cos(angle)<sup>exponent</sup>: a higher <code>GL_SPOT_EXPONENT</code> concentrates it at the "
               "centre.</p>", WHOLE_LIGHT),
        "es": ("Corte y exponente del foco",
               "<p>Un foco ilumina solo el cono de <code>GL_SPOT_CUTOFF</code> grados alrededor de "
               "<code>GL_SPOT_DIRECTION</code> (180, el valor inicial, significa sin cono). Dentro, la luz se multiplica "
               "por cos(ángulo)<sup>exponente</sup>: un <code>GL_SPOT_EXPONENT</code> mayor la concentra en el "
               "centro.</p>", WHOLE_LIGHT),
    },
    "alpha": {
        "en": ("Alpha",
               "<p>The alpha of a lit colour is the alpha of the material's diffuse reflectivity: no light changes it. "
               "With blending on (<code>GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA</code>), it says how much of the sphere "
               "covers what is behind.</p>", None),
        "es": ("Alfa",
               "<p>El alfa de un color iluminado es el alfa de la reflectividad difusa del material: ninguna luz lo "
               "cambia. Con la mezcla activa (<code>GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA</code>) indica cuánto tapa la "
               "esfera lo que hay detrás.</p>", None),
    },
    "normal": {
        "en": ("glNormal and GL_NORMALIZE",
               "<p><code>glNormal3f</code> gives the normal of the next vertices; it need not have length 1 (the "
               "initial one is (0, 0, 1)). Normals are transformed by the inverse transpose of the modelview, so "
               "<code>glScalef</code> changes their length, and lighting grows too bright or too dark. "
               "<code>GL_NORMALIZE</code> (off by default) makes them unit length again; "
               "<code>GL_RESCALE_NORMAL</code> undoes a uniform scale.</p>", None),
        "es": ("glNormal y GL_NORMALIZE",
               "<p><code>glNormal3f</code> da la normal de los vértices siguientes; no tiene por qué estar normalizada "
               "(la inicial es (0, 0, 1)). Las normales se transforman por la inversa traspuesta de la matriz de modelo "
               "y vista, así que <code>glScalef</code> cambia su longitud y la iluminación queda demasiado clara u "
               "oscura. <code>GL_NORMALIZE</code> (deshabilitada por defecto) las vuelve unitarias; "
               "<code>GL_RESCALE_NORMAL</code> deshace una escala uniforme.</p>", None),
    },
    "shade": {
        "en": ("glShadeModel: flat and smooth",
               "<p>Lighting is computed at the vertices. <code>GL_SMOOTH</code> (Gouraud) interpolates their colours "
               "across each polygon; <code>GL_FLAT</code> gives the whole polygon the colour of one vertex, its "
               "provoking vertex (the last one, for quad strips). Click a facet: the inspector names it.</p>", None),
        "es": ("glShadeModel: plano y suave",
               "<p>La iluminación se calcula en los vértices. <code>GL_SMOOTH</code> (Gouraud) interpola sus colores "
               "sobre cada polígono; <code>GL_FLAT</code> da a todo el polígono el color de un vértice, el vértice "
               "provocador (el último, en las tiras de cuadriláteros). Haga clic en una faceta: el inspector lo "
               "nombra.</p>", None),
    },
    "faces": {
        "en": ("glLight and glMaterial, with faces",
               "<p><code>glMaterial</code> sets the material of <code>GL_FRONT</code>, <code>GL_BACK</code> or "
               "<code>GL_FRONT_AND_BACK</code>. The back material is used only with two-sided lighting "
               "(<code>GL_LIGHT_MODEL_TWO_SIDE</code>), which lights back faces with the normal reversed. Without it, "
               "the inside of the sphere shows the front colours.</p>", None),
        "es": ("glLight y glMaterial, con caras",
               "<p><code>glMaterial</code> define el material de <code>GL_FRONT</code> (cara anterior), "
               "<code>GL_BACK</code> (posterior) o <code>GL_FRONT_AND_BACK</code>. El material posterior solo se usa con "
               "la iluminación de dos caras (<code>GL_LIGHT_MODEL_TWO_SIDE</code>), que ilumina las caras posteriores con "
               "la normal invertida. Sin ella, el interior de la esfera muestra los colores de la cara anterior.</p>",
               None),
    },
}
