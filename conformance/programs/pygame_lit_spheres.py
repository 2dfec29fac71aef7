# pyfixedgl-compare: frames=4 keys=1:KEY_LEFT,2:KEY_RIGHT,3:l
"""pygame window with fixed-function lighting: gluSphere planets on a turntable; arrow keys
turn it (pygame.key.get_pressed), 'l' toggles lighting; clock.tick(60)."""
import pygame
from pygame.locals import *
from OpenGL.GL import *
from OpenGL.GLU import *


def setup_lighting():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (5.0, 5.0, 5.0, 1.0))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)


def main():
    pygame.init()
    size = (256, 192)
    pygame.display.set_mode(size, DOUBLEBUF | OPENGL)
    pygame.display.set_caption("lit spheres")
    glMatrixMode(GL_PROJECTION)
    gluPerspective(45, size[0] / size[1], 0.1, 50.0)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    glClearColor(0.1, 0.1, 0.2, 1.0)
    setup_lighting()
    quad = gluNewQuadric()
    gluQuadricNormals(quad, GLU_SMOOTH)
    clock = pygame.time.Clock()
    turn = 0.0
    lighting = True
    running = True
    while running:
        for event in pygame.event.get():
            if event.type == QUIT:
                running = False
            elif event.type == KEYDOWN:
                if event.key == K_ESCAPE:
                    running = False
                elif event.key == K_l:
                    lighting = not lighting
        keys = pygame.key.get_pressed()
        if keys[K_LEFT]:
            turn -= 15.0
        if keys[K_RIGHT]:
            turn += 25.0
        if lighting:
            glEnable(GL_LIGHTING)
        else:
            glDisable(GL_LIGHTING)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glLoadIdentity()
        gluLookAt(0, 2, 7, 0, 0, 0, 0, 1, 0)
        glRotatef(turn, 0, 1, 0)
        for i, color in enumerate([(1, 0.2, 0.2), (0.2, 1, 0.2), (0.2, 0.4, 1), (1, 1, 0.3)]):
            glPushMatrix()
            glRotatef(i * 90.0, 0, 1, 0)
            glTranslatef(2.0, 0, 0)
            glColor3f(*color)
            gluSphere(quad, 0.5 + 0.1 * i, 20, 14)
            glPopMatrix()
        pygame.display.flip()
        clock.tick(60)
    pygame.quit()


if __name__ == "__main__":
    main()
